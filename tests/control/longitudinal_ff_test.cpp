// The longitudinal feed-forward (control/controllers/longitudinal_ff) against the simulator's
// own force balance, and the profile's planned acceleration (trajectory::planned_accel_mps2)
// on hand-made profiles whose figures are worked out again here.
#include "control/controllers/longitudinal_ff.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/control_params.hpp"
#include "control/control_step.hpp"
#include "control/trajectory/grip_speed.hpp"
#include "control/trajectory/speed_profile.hpp"
#include "sim/tools/racing_inputs.hpp"
#include "sim/vehicle/vehicle_model.hpp"
#include "sim/vehicle/vehicle_params.hpp"
#include "tests/control/control_step_util.hpp"

namespace fsae::control {
namespace {

using controllers::longitudinal_feedforward;
using controllers::LongitudinalFfConfig;

constexpr LongitudinalFfConfig kFull{1.0, 0.15, 1.0};

// The simulated car's acceleration over one step with the actuators already at `ff`'s shares.
double sim_accel_mps2(const controllers::LongitudinalFf& ff, double speed_mps) {
  const sim::VehicleParams p = sim::vehicle_section().defaults();
  sim::VehicleModel car(p);
  sim::VehicleState s;
  s.vx_mps = speed_mps;
  s.drive_frac = ff.throttle;
  s.brake_frac = ff.brake;
  car.reset(s);
  car.step({0.0, ff.throttle, ff.brake, true});
  return (car.state().vx_mps - speed_mps) / p.step_s;
}

// The car control plans for: [vehicle.dynamics] with [vehicle]'s wheelbase, as make_control_config
// builds it.
racing::CarLimits default_car() {
  return control_car(default_control_params());
}

TEST(ControlLongitudinalFf, TheSimulatedCarGivesThePlannedAcceleration) {
  const racing::CarLimits car = sim::tools::car_limits_from(sim::vehicle_section().defaults());
  int checked = 0;
  for (const double v : {2.0, 6.0, 10.0, 15.0, 20.0}) {
    for (const double a : {-9.0, -6.0, -2.0, 0.0, 1.0, 3.0}) {
      const controllers::LongitudinalFf ff = longitudinal_feedforward(kFull, car, a, v);
      if (ff.throttle >= 1.0 || ff.brake >= 1.0) continue;  // beyond the car: clamped below
      EXPECT_NEAR(sim_accel_mps2(ff, v), a, 0.02) << v << " m/s, " << a << " m/s^2";
      ++checked;
    }
  }
  EXPECT_GE(checked, 25) << "most of the grid is within the car";
}

TEST(ControlLongitudinalFf, ForcesWorkedOutForTheDefaultCar) {
  const racing::CarLimits car = default_car();
  // 8 m/s, +2 m/s^2: 650 N + drag 0.5 * 1.2 * 1.1 * 64 = 42.24 N + rolling 0.015 * 325 * 9.81 =
  // 47.82 N, over the motors' 2 * 40 * 4.5 / 0.2575 = 1398.06 N (power allows 2000 N there).
  controllers::LongitudinalFf ff = longitudinal_feedforward(kFull, car, 2.0, 8.0);
  EXPECT_NEAR(ff.throttle, 740.06 / 1398.06, 1e-4);
  EXPECT_EQ(ff.brake, 0.0);
  // 10 m/s, -8 m/s^2: -2600 + 66 + 47.82 N over the brakes' 3200 N.
  ff = longitudinal_feedforward(kFull, car, -8.0, 10.0);
  EXPECT_NEAR(ff.brake, 2486.18 / 3200.0, 1e-4);
  EXPECT_EQ(ff.throttle, 0.0);
  // Beyond the car: clamped to full; half the gain, half the share.
  EXPECT_EQ(longitudinal_feedforward(kFull, car, -20.0, 10.0).brake, 1.0);
  EXPECT_EQ(longitudinal_feedforward(kFull, car, 8.0, 10.0).throttle, 1.0);
  EXPECT_NEAR(longitudinal_feedforward({0.5, 0.15, 1.0}, car, -8.0, 10.0).brake,
              0.5 * 2486.18 / 3200.0, 1e-4);
}

TEST(ControlLongitudinalFf, NoGainOrBadInputGivesNone) {
  const racing::CarLimits car = default_car();
  for (const auto& ff : {longitudinal_feedforward({0.0, 0.15, 1.0}, car, -8.0, 10.0),
                         longitudinal_feedforward(kFull, car, NAN, 10.0),
                         longitudinal_feedforward(kFull, car, -8.0, INFINITY)}) {
    EXPECT_EQ(ff.throttle, 0.0);
    EXPECT_EQ(ff.brake, 0.0);
  }
}

// Waypoints 20 m apart going north, with the profile's speeds given.
struct Line {
  std::unique_ptr<map::Map> map = std::make_unique<map::Map>();
  trajectory::SpeedProfile profile;
  Line(std::initializer_list<double> speeds, bool closed = false) {
    map->has_datum = true;
    map->closed = closed;
    for (const double v : speeds) {
      map->waypoints[map->waypoint_count] = {{0.0, 20.0 * static_cast<double>(profile.count)}, 0.0};
      profile.speed_mps[profile.count++] = v;
      ++map->waypoint_count;
    }
  }
  double accel(std::size_t next, double d_m, double ahead_m = 0.0, double top = 15.0) const {
    return trajectory::planned_accel_mps2(profile, *map, next, d_m, ahead_m, 2.5, top);
  }
};

TEST(ControlPlannedAccel, ASpeedingUpSegmentPlansItsConstantAcceleration) {
  const Line l{4.0, 8.0, 8.0};
  // (64 - 16) / (2 * 20) = 1.2 m/s^2 anywhere on the segment; level after it.
  EXPECT_NEAR(l.accel(1, 19.0), 1.2, 1e-12);
  EXPECT_NEAR(l.accel(1, 0.5), 1.2, 1e-12);
  EXPECT_EQ(l.accel(2, 10.0), 0.0);
  // No segment leads to an open map's first waypoint.
  EXPECT_EQ(l.accel(0, 5.0), 0.0);
  EXPECT_EQ(l.accel(3, 5.0), 0.0) << "past the end";
}

TEST(ControlPlannedAccel, ASlowerSegmentBrakesOnlyOnItsBrakingCurve) {
  const Line l{8.0, 4.0};
  // The curve sqrt(16 + 5 d) meets 8 m/s at d = 9.6 m: 0 before it, -2.5 on it.
  EXPECT_EQ(l.accel(1, 9.7), 0.0);
  EXPECT_EQ(l.accel(1, 9.5), -2.5);
  EXPECT_EQ(l.accel(1, 0.0), -2.5);
  // Where the curve is at the loop's cap the loop asks the cap: nothing planned.
  EXPECT_EQ(l.accel(1, 5.0, 0.0, 6.0), 0.0);
}

TEST(ControlPlannedAccel, ThePreviewReadsAheadOntoTheNextSegment) {
  const Line l{8.0, 4.0, 8.0};
  // 10 m before waypoint 1, 0.5 m ahead: 9.5 m before it, on the curve.
  EXPECT_EQ(l.accel(1, 10.0, 0.5), -2.5);
  // 1 m before waypoint 1, 3 m ahead: 18 m before waypoint 2, speeding up at 1.2 m/s^2.
  EXPECT_NEAR(l.accel(1, 1.0, 3.0), 1.2, 1e-12);
  // A lap wraps: the segment into waypoint 0 comes from the last waypoint.
  const Line lap({4.0, 8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 4.0, 4.0, 4.0, 4.0,
                  4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0},
                 true);
  EXPECT_EQ(lap.accel(0, 5.0), 0.0) << "4 -> 4 m/s: level";
  EXPECT_NEAR(lap.accel(1, 5.0), 1.2, 1e-12);
  EXPECT_EQ(lap.accel(12, 1.0), -2.5);
  EXPECT_EQ(lap.accel(1, 5.0, NAN), 0.0) << "non-finite input plans nothing";
}

// config/race.toml (scripts/mission --race) loads over the defaults and is the grip rule with
// the full throttle its profile plans with (tests run from the source root).
TEST(ControlRaceOverlay, LoadsAsTheGripRuleAtFullThrottle) {
  ControlParams p;
  config::Loader loader;
  bind_control_params(loader, p);
  loader.load_file("config/race.toml");
  ControlConfig c;
  ASSERT_TRUE(make_control_config(p, c).ok());
  EXPECT_EQ(c.grip.rule, trajectory::SpeedRule::grip);
  EXPECT_GT(c.grip.grip_fraction, 0.0);
  EXPECT_LT(c.grip.grip_fraction, 1.0) << "race pace keeps a margin below the grip";
  EXPECT_EQ(c.throttle.out_max, 1.0);
  EXPECT_GT(c.longitudinal.gain, 0.0) << "the profile's braking is fed forward";
  EXPECT_GT(c.stanley.yaw_rate_gain_s, 0.0) << "the Stanley is damped at the grip rule's speeds";
  // Only the pace changes: the car and the safety-related keys keep their defaults.
  const ControlParams d = default_control_params();
  EXPECT_EQ(p.dynamics.brake_force_max_n, d.dynamics.brake_force_max_n);
  EXPECT_EQ(p.supervision.fence_distance_m, d.supervision.fence_distance_m);
  EXPECT_EQ(p.brake.max_fraction, d.brake.max_fraction);
}

// In the loop: a car on the braking curve into the end of an open map, at the desired speed,
// brakes from the step it is there; the PIDs alone (no overspeed past the dead band) do not.
ActuatorCommand on_the_braking_curve(double gain, ControlState& s) {
  ControlConfig c = test::default_config();
  c.longitudinal.gain = gain;
  // Waypoints at 5.5 .. 27.5 m, 0 m/s at the last, 2.5 m/s^2 into it: 10 m/s (the cap) at
  // the first, sqrt(2 * 2.5 * 16.5) = 9.08 m/s at the second, 11 m.
  const auto pm = test::north_route(5, c);
  ControlOutput out = control_step(c, *pm, s, test::healthy(0, {0.0, 8.0}, 9.5));
  const double desired = out.desired_speed_mps;
  out = control_step(c, *pm, s, test::healthy(10 * test::kMs, {0.0, 8.05}, desired));
  EXPECT_EQ(out.mode, ControlMode::following);
  EXPECT_EQ(out.next_waypoint, 1u);
  EXPECT_LT(desired, c.speed.max_speed_mps) << "on the curve, below the cap";
  return out.command;
}

TEST(ControlLongitudinalFf, TheLoopBrakesOnTheCurveFromItsFirstStep) {
  ControlState fed;
  const ActuatorCommand with = on_the_braking_curve(1.0, fed);
  // -2.5 m/s^2 on 325 kg less about 80 N of drag and rolling, over 3200 N: about 0.23.
  EXPECT_NEAR(fed.planned_accel_mps2, -2.5, 1e-9);
  EXPECT_GT(with.brake, 0.2);
  EXPECT_LT(with.brake, 0.26);
  EXPECT_EQ(with.throttle, 0.0);
  ControlState alone;
  const ActuatorCommand without = on_the_braking_curve(0.0, alone);
  EXPECT_EQ(without.brake, 0.0);
}

}  // namespace
}  // namespace fsae::control
