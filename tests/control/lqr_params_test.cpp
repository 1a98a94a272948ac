// [control.lqr]'s model is declared in control/ (which may not include sim/) with defaults
// equal to the simulator's [sim.vehicle]: this holds them equal, so a change to one side that
// forgets the other fails here rather than as a worse lap.
#include <gtest/gtest.h>

#include "control/control_params.hpp"
#include "sim/vehicle/vehicle_params.hpp"

namespace fsae::control {
namespace {

TEST(ControlLqrParams, ModelDefaultsAreTheSimulatedCars) {
  const LqrParams c = lqr_section().defaults();
  const sim::VehicleParams v = sim::vehicle_section().defaults();
  EXPECT_EQ(c.mass_kg, v.mass_kg);
  EXPECT_EQ(c.yaw_inertia_kgm2, v.yaw_inertia_kgm2);
  EXPECT_EQ(c.cornering_stiffness_front_npr, v.cornering_stiffness_front_npr);
  EXPECT_EQ(c.cornering_stiffness_rear_npr, v.cornering_stiffness_rear_npr);
  EXPECT_EQ(c.steer_lag_s, v.steer_lag_s);
  // Both take the geometry from [vehicle].
  EXPECT_EQ(c.wheelbase_m, v.wheelbase_m);
  EXPECT_EQ(c.cg_to_front_m, v.cg_to_front_m);
}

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
  EXPECT_THROW(loader.set("control.lqr.mass_kg", "5"), config::ConfigError);
}

}  // namespace
}  // namespace fsae::control
