// [vehicle.dynamics] is declared once (config/vehicle_dynamics.hpp) and read by every part that
// needs the car's figures: the LQR's design model and the grip rule's car (control), the
// simulator's vehicle model and scenarios (sim), and the lap-time bound's adapter (sim/tools).
// Each test sets a figure through the one declaration and finds it in that consumer; the
// expected values are worked out here from the physics, not read back from the code.
#include "config/vehicle_dynamics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "control/control_params.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/tools/racing_inputs.hpp"
#include "sim/vehicle/vehicle_model.hpp"
#include "sim/vehicle/vehicle_params.hpp"

namespace fsae::control {
namespace {

constexpr double kG = 9.81;

ControlConfig configured(const ControlParams& p) {
  ControlConfig c;
  const map::Status s = make_control_config(p, c);
  EXPECT_TRUE(s.ok()) << s.error;
  return c;
}

TEST(ControlVehicleDynamics, TheGripRulesCarIsTheDeclaration) {
  config::Loader loader;
  ControlParams p;
  bind_control_params(loader, p);
  loader.set("vehicle.dynamics.friction_coefficient", "1.0");
  loader.set("vehicle.dynamics.mass_kg", "400");
  loader.set("vehicle.dynamics.brake_force_max_n", "3000");
  loader.set("vehicle.dynamics.top_speed_mps", "20");
  const ControlConfig c = configured(p);
  EXPECT_EQ(c.car.friction_coefficient, 1.0);
  EXPECT_EQ(c.car.mass_kg, 400.0);
  EXPECT_EQ(c.car.top_speed_mps, 20.0);
  EXPECT_EQ(c.car.motor_count, 2);
  // The wheelbase is [vehicle]'s (the geometry), not a copy in the car's figures.
  EXPECT_EQ(c.car.wheelbase_m, p.stanley.wheelbase_m);
  // Braking to the next waypoint: the lesser of 0.8 of mu g (7.85) and the brakes (7.5 m/s^2).
  EXPECT_DOUBLE_EQ(c.grip.decel_mps2, std::min(0.8 * 1.0 * kG, 3000.0 / 400.0));
  EXPECT_EQ(c.grip.top_speed_mps, 20.0);
}

// The control side bound to a loader, and the configuration its defaults give (the reference a
// changed figure must move away from).
struct ControlSide {
  ControlSide() {
    bind_control_params(loader, p);
    d = configured(p);
  }
  config::Loader loader;
  ControlParams p;
  ControlConfig d;
};

TEST(ControlVehicleDynamics, TheLqrModelIsTheDeclaration) {
  ControlSide side;
  config::Loader& loader = side.loader;
  ControlParams& p = side.p;
  const ControlConfig& d = side.d;
  loader.set("vehicle.dynamics.mass_kg", "400");
  loader.set("vehicle.dynamics.cornering_stiffness_front_npr", "30000");
  loader.set("vehicle.dynamics.cornering_stiffness_rear_npr", "20000");
  loader.set("vehicle.dynamics.steer_lag_s", "0.05");
  const ControlConfig c = configured(p);
  EXPECT_EQ(c.lqr.steer_lag_s, 0.05);
  // Rajamani §3.2's steady steer per curvature, L + K_V v^2, with K_V from these figures: the
  // car now oversteers (front stiffer than rear), so it is below the wheelbase.
  const double big_l = p.lqr.wheelbase_m, lf = p.lqr.cg_to_front_m, lr = big_l - lf;
  const double kv = 400.0 * lr / (30000.0 * big_l) - 400.0 * lf / (20000.0 * big_l);
  ASSERT_GT(c.lqr.count, 1U);
  ASSERT_EQ(c.lqr.count, d.lqr.count);
  for (std::size_t i = 0; i < c.lqr.count; ++i) {
    const double v = c.lqr.table[i].speed_mps;
    EXPECT_NEAR(c.lqr.table[i].steer_per_curvature_rad_m, big_l + kv * v * v, 1e-12) << v;
    EXPECT_NE(c.lqr.table[i].k[0], d.lqr.table[i].k[0]) << "gains designed for the new car, " << v;
  }
}

TEST(ControlVehicleDynamics, TheYawInertiaReachesTheLqrGains) {
  ControlSide side;
  side.loader.set("vehicle.dynamics.yaw_inertia_kgm2", "320");
  const ControlConfig c = configured(side.p);
  const ControlConfig& d = side.d;
  ASSERT_EQ(c.lqr.count, d.lqr.count);
  // The steady state does not involve the inertia; the transient gains do.
  EXPECT_EQ(c.lqr.table[5].steer_per_curvature_rad_m, d.lqr.table[5].steer_per_curvature_rad_m);
  EXPECT_NE(c.lqr.table[5].k[3], d.lqr.table[5].k[3]);
}

// A shipped scenario's text (the tests run from the repository's root).
std::string scenario_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ControlVehicleDynamics, OneFileGivesTheControllerAndTheSimulatorOneCar) {
  // fsae-control binds the control side, fsae-sim and fsae-laptime the simulator's: both read
  // the same table of the same file.
  const std::string file = "[vehicle.dynamics]\nmass_kg = 410\nmotor_power_max_w = 5000\n";
  config::Loader control_loader;
  ControlParams p;
  bind_control_params(control_loader, p);
  control_loader.load_string(file, "car.toml");
  config::Loader sim_loader;
  sim::VehicleParams v;
  sim::bind_vehicle_params(sim_loader, v);
  sim_loader.load_string(file, "car.toml");
  EXPECT_EQ(configured(p).car.mass_kg, 410.0);
  EXPECT_EQ(v.mass_kg, 410.0);
  EXPECT_EQ(v.step_s, 0.001) << "[sim.vehicle]'s own keys keep their defaults";
  // The vehicle model drives on it: at 20 m/s two 5 kW motors give 2 x 5000 / 20 N, below
  // their torque limit (2 x 40 N m x 4.5 / 0.2575 m = 1398 N) and short of the top-speed fade.
  const sim::VehicleModel model(v);
  EXPECT_NEAR(model.max_drive_force_n(20.0), 500.0, 1e-9);
  // A scenario's own [vehicle.dynamics] overrides the configured car, key by key.
  const sim::Scenario s =
      sim::parse_scenario(scenario_text("config/scenarios/paper-loop.toml") +
                              "\n[vehicle.dynamics]\nfriction_coefficient = 0.9\n",
                          "paper-loop.toml", &v);
  EXPECT_EQ(s.vehicle.friction_coefficient, 0.9);
  EXPECT_EQ(s.vehicle.mass_kg, 410.0);
  // The lap-time bound's car is the same figures through the same adapter as the grip rule's.
  const racing::CarLimits bound = sim::tools::car_limits_from(s.vehicle);
  EXPECT_EQ(bound.friction_coefficient, 0.9);
  EXPECT_EQ(bound.mass_kg, 410.0);
  EXPECT_EQ(bound.motor_power_max_w, 5000.0);
  EXPECT_EQ(bound.motor_count, configured(p).car.motor_count);
  EXPECT_EQ(bound.wheelbase_m, configured(p).car.wheelbase_m);
}

TEST(ControlVehicleDynamics, TheOldCopiesAreGone) {
  config::Loader control_loader;
  ControlParams p;
  bind_control_params(control_loader, p);
  for (const char* key : {"control.lqr.mass_kg", "control.lqr.steer_lag_s", "control.car.mass_kg",
                          "control.car.friction_coefficient"}) {
    EXPECT_THROW(control_loader.set(key, "1"), config::ConfigError) << key;
  }
  config::Loader sim_loader;
  sim::VehicleParams v;
  sim::bind_vehicle_params(sim_loader, v);
  for (const char* key : {"sim.vehicle.mass_kg", "sim.vehicle.friction_coefficient"}) {
    EXPECT_THROW(sim_loader.set(key, "1"), config::ConfigError) << key;
  }
  // The declaration's range guards every consumer at once.
  EXPECT_THROW(control_loader.set("vehicle.dynamics.mass_kg", "5"), config::ConfigError);
  EXPECT_THROW(sim_loader.set("vehicle.dynamics.mass_kg", "5"), config::ConfigError);
}

}  // namespace
}  // namespace fsae::control
