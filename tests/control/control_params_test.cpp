#include "control/control_params.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace fsae::control {
namespace {

TEST(ControlParams, DefaultsAreTheDocumentedFigures) {
  const ControlParams p = default_control_params();
  // research/original-system.md §3.2 and §5.4, paper §6: written again here.
  EXPECT_DOUBLE_EQ(p.recording.spacing_m, 5.5);
  EXPECT_DOUBLE_EQ(p.trajectory.waypoint_radius_m, 2.5);
  EXPECT_DOUBLE_EQ(p.supervision.fence_distance_m, 2.75);
  EXPECT_EQ(p.trajectory.spline_waypoints, 3);
  // Stanley: the better of the two in fsae-bench-drive (control_params.cpp has the figures).
  EXPECT_EQ(p.steering.controller, "stanley");
  ControlConfig c;
  ASSERT_TRUE(make_control_config(p, c).ok());
  EXPECT_EQ(c.lateral, LateralController::stanley);
  EXPECT_DOUBLE_EQ(c.steering.out_min, -1.0);
  EXPECT_DOUBLE_EQ(c.throttle.out_min, 0.0);
}

TEST(ControlParams, LoadsFromTomlAndRejectsBadValues) {
  ControlParams p;
  config::Loader loader;
  bind_control_params(loader, p);
  loader.load_string(
      "[control.steering]\ncontroller = \"heading_pid\"\n[control.trajectory]\nwaypoint_radius_m = "
      "3.0\n",
      "car.toml");
  EXPECT_EQ(p.steering.controller, "heading_pid");
  EXPECT_DOUBLE_EQ(p.trajectory.waypoint_radius_m, 3.0);
  ControlConfig c;
  ASSERT_TRUE(make_control_config(p, c).ok());
  EXPECT_EQ(c.lateral, LateralController::heading_pid);

  EXPECT_THROW(loader.load_string("[control.steering]\ncontroller = \"mpc\"\n", "x.toml"),
               config::ConfigError);
  EXPECT_THROW(loader.load_string("[control.trajectory]\nwaypoint_radius_m = 11\n", "x.toml"),
               config::ConfigError);
  EXPECT_THROW(loader.load_string("[control.speed]\nmax_speed = 5\n", "x.toml"),
               config::ConfigError);
}

TEST(ControlParams, PrintedConfigLoadsBackToTheSameValues) {
  ControlParams p;
  config::Loader loader;
  bind_control_params(loader, p);
  loader.set("control.stanley.gain_per_s", "2.5");
  loader.set("control.recording.spacing_m", "3");
  std::ostringstream printed;
  loader.print(printed);
  ControlParams q;
  config::Loader again;
  bind_control_params(again, q);
  again.load_string(printed.str(), "printed.toml");
  EXPECT_DOUBLE_EQ(q.stanley.gain_per_s, 2.5);
  EXPECT_DOUBLE_EQ(q.recording.spacing_m, 3.0);
  EXPECT_EQ(q.steering.controller, p.steering.controller);
  EXPECT_EQ(printed.str().find("[control.supervision]") != std::string::npos, true);
}

TEST(ControlParams, CrossKeyRulesNameTheKeys) {
  ControlParams p = default_control_params();
  ControlConfig c;
  p.trajectory.pass_capture_m = p.trajectory.waypoint_radius_m;
  EXPECT_NE(make_control_config(p, c).error.find("control.trajectory.pass_capture_m"),
            std::string::npos);
  p = default_control_params();
  p.speed.creep_speed_mps = p.speed.max_speed_mps;
  EXPECT_NE(make_control_config(p, c).error.find("control.speed.creep_speed_mps"),
            std::string::npos);
  p = default_control_params();
  p.speed.max_speed_mps = 0.5;
  p.speed.creep_speed_mps = 0.1;
  p.brake.stop_speed_mps = 0.5;
  EXPECT_NE(make_control_config(p, c).error.find("control.brake.stop_speed_mps"),
            std::string::npos);
}

}  // namespace
}  // namespace fsae::control
