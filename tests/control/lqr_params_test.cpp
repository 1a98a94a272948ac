// [control.lqr]'s design choices pick and shape the LQR (its model's car is [vehicle.dynamics]:
// tests/control/vehicle_dynamics_test.cpp).
#include <gtest/gtest.h>

#include "control/control_params.hpp"

namespace fsae::control {
namespace {

TEST(ControlLqrParams, TheControllerIsChosenByName) {
  config::Loader loader;
  ControlParams p;
  bind_control_params(loader, p);
  loader.set("control.steering.controller", "lqr");
  loader.set("control.lqr.lateral_error_m", "0.2");
  ControlConfig c;
  ASSERT_TRUE(make_control_config(p, c).ok());
  EXPECT_EQ(c.lateral, LateralController::lqr);
  EXPECT_DOUBLE_EQ(p.lqr.lateral_error_m, 0.2);
  EXPECT_GT(c.lqr.count, 0U);
  EXPECT_THROW(loader.set("control.lqr.lateral_error_m", "0"), config::ConfigError);
}

}  // namespace
}  // namespace fsae::control
