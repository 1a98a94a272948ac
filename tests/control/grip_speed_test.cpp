// The grip rule's speed profile (issue 17 item 3): control/trajectory/grip_speed and its use by
// prepare_map and control_step. Expected figures are worked out here from the physics, not
// read back from the code.
#include "control/trajectory/grip_speed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "control/control_step.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::control {
namespace {

using trajectory::GripSpeedConfig;
using trajectory::SpeedRule;

constexpr double kG = 9.81;

ControlConfig grip_config(double fraction) {
  ControlParams p = default_control_params();
  p.grip.rule = "grip";
  p.grip.grip_fraction = fraction;
  ControlConfig c;
  const map::Status s = make_control_config(p, c);
  EXPECT_TRUE(s.ok()) << s.error;
  return c;
}

// A closed circle of radius r, n waypoints.
std::unique_ptr<map::Map> circle(double r_m, std::size_t n) {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  m->closed = true;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    m->waypoints[m->waypoint_count++] = {{r_m * std::cos(a), r_m * std::sin(a)}, 0.0};
  }
  return m;
}

std::unique_ptr<map::Map> straight(std::size_t n, double spacing_m) {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  for (std::size_t i = 0; i < n; ++i) {
    m->waypoints[m->waypoint_count++] = {{0.0, static_cast<double>(i) * spacing_m}, 0.0};
  }
  return m;
}

TEST(ControlGripSpeed, CurvatureRuleIsTheDefault) {
  ControlConfig c;
  ASSERT_TRUE(make_control_config(default_control_params(), c).ok());
  EXPECT_EQ(c.grip.rule, SpeedRule::curvature);
}

TEST(ControlGripSpeed, ACircleIsDrivenAtTheGripFractionsCornerSpeed) {
  const double r = 20.0;
  const auto m = circle(r, 120);  // chord 1.05 m: the three-point circle is the circle
  for (const double f : {0.5, 0.8, 1.0}) {
    const ControlConfig c = grip_config(f);
    auto pm = std::make_unique<PreparedMap>();
    ASSERT_TRUE(prepare_map(*m, c, *pm).ok());
    // Steady cornering on a circle: the whole friction circle goes sideways, less the little
    // drag and rolling resistance ask of it, so v^2 / r just under f mu g.
    const double v_corner = std::sqrt(f * 1.3 * kG * r);
    for (std::size_t i = 0; i < pm->profile.count; ++i) {
      EXPECT_LE(pm->profile.speed_mps[i], v_corner * 1.0001) << "f " << f << " point " << i;
      EXPECT_GE(pm->profile.speed_mps[i], v_corner * 0.97) << "f " << f << " point " << i;
    }
  }
}

TEST(ControlGripSpeed, AnOpenMapBrakesToAStopWithinTheBrakesAndTheGrip) {
  const auto m = straight(60, 2.0);  // 118 m
  const ControlConfig c = grip_config(0.8);
  auto pm = std::make_unique<PreparedMap>();
  ASSERT_TRUE(prepare_map(*m, c, *pm).ok());
  const std::size_t n = pm->profile.count;
  EXPECT_EQ(pm->profile.speed_mps[n - 1], 0.0);
  // The brakes' 3200 N on 325 kg (9.85 m/s^2) or 0.8 mu g (10.2 m/s^2): the brakes, helped by
  // drag (at most 1.1 * 1.2 / 2 * 22.5^2 = 334 N) and rolling (48 N).
  const double decel_max = (3200.0 + 334.0 + 48.0) / 325.0;
  double peak = 0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double v0 = pm->profile.speed_mps[i], v1 = pm->profile.speed_mps[i + 1];
    const double a = (v0 * v0 - v1 * v1) / (2.0 * 2.0);
    EXPECT_LE(a, decel_max * 1.0001) << "segment " << i;
    peak = std::max(peak, v0);
  }
  // Faster than the curvature rule's 10 m/s cap: the straight is long enough to pass it.
  EXPECT_GT(peak, 15.0);
}

TEST(ControlGripSpeed, AWaypointsOwnLimitHoldsAndIsBrakedFor) {
  auto m = straight(60, 2.0);
  m->waypoints[30].speed_limit_mps = 4.0;
  const ControlConfig c = grip_config(0.8);
  auto pm = std::make_unique<PreparedMap>();
  ASSERT_TRUE(prepare_map(*m, c, *pm).ok());
  EXPECT_LE(pm->profile.speed_mps[30], 4.0);
  // Two metres before it, at most the braking curve at the configured deceleration.
  EXPECT_LE(pm->profile.speed_mps[29], std::sqrt(16.0 + 2.0 * c.grip.decel_mps2 * 2.0) + 1e-9);
  EXPECT_GT(pm->profile.speed_mps[29], 4.0);
}

TEST(ControlGripSpeed, TwoWaypointsAtOnePlaceAreRefusedByName) {
  auto m = straight(10, 2.0);
  m->waypoints[4].pos = m->waypoints[3].pos;
  const ControlConfig c = grip_config(0.8);
  auto pm = std::make_unique<PreparedMap>();
  const map::Status s = prepare_map(*m, c, *pm);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error.find("grip speed profile"), std::string::npos) << s.error;
  EXPECT_NE(s.error.find("segment"), std::string::npos) << s.error;
  // The curvature rule takes the same map as it always has.
  ControlConfig curv;
  ASSERT_TRUE(make_control_config(default_control_params(), curv).ok());
  EXPECT_TRUE(prepare_map(*m, curv, *pm).ok());
}

TEST(ControlGripSpeed, SigmaBoundsOutOfOrderAreRefused) {
  ControlParams p = default_control_params();
  p.grip.sigma_good_m = 1.0;
  p.grip.sigma_poor_m = 1.0;
  ControlConfig c;
  const map::Status s = make_control_config(p, c);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error.find("control.grip.sigma_poor_m"), std::string::npos) << s.error;
}

TEST(ControlGripSpeed, ConfidenceFractionAcrossItsRange) {
  GripSpeedConfig g;
  g.sigma_good_m = 0.3;
  g.sigma_poor_m = 2.0;
  g.poor_fraction = 0.6;
  EXPECT_EQ(trajectory::confidence_fraction(g, 0.0), 1.0);
  EXPECT_EQ(trajectory::confidence_fraction(g, 0.3), 1.0);
  EXPECT_LT(trajectory::confidence_fraction(g, 0.31), 1.0);
  EXPECT_NEAR(trajectory::confidence_fraction(g, 1.15), 0.8, 1e-12);  // half way
  EXPECT_GT(trajectory::confidence_fraction(g, 1.99), 0.6);
  EXPECT_EQ(trajectory::confidence_fraction(g, 2.0), 0.6);
  EXPECT_EQ(trajectory::confidence_fraction(g, 50.0), 0.6);
  EXPECT_EQ(trajectory::confidence_fraction(g, NAN), 0.6);
  EXPECT_EQ(trajectory::confidence_fraction(g, INFINITY), 0.6);
}

// The loop's desired speed, through control_step, on the circle: poor localisation lowers it
// by the square root of the lost grip, and the step stays allocation-free.
TEST(ControlGripSpeed, PoorLocalisationSlowsTheCarInTheLoop) {
  ASSERT_TRUE(rt::alloc_counting_active());
  const double r = 20.0;
  const auto m = circle(r, 120);
  const ControlConfig c = grip_config(0.8);
  auto pm = std::make_unique<PreparedMap>();
  ASSERT_TRUE(prepare_map(*m, c, *pm).ok());
  auto desired_at = [&](double sigma_m) {
    ControlState s;
    ControlInput in;
    in.estimate = {0, {r, 0.0}, 0.0, 5.0, false};  // on the circle, heading north (its tangent)
    in.estimate.position_sigma_m = sigma_m;
    in.sensors = {false, false, false};
    in.gate.driving_allowed = true;
    in.engage = true;
    ControlOutput out{};
    const rt::HeapCalls before = rt::thread_heap_calls();
    for (int i = 0; i < 3; ++i) {
      in.now_ns = i * 10'000'000;
      in.estimate.stamp_ns = in.now_ns;
      out = control_step(c, *pm, s, in);
    }
    EXPECT_EQ((rt::thread_heap_calls() - before).total(), 0U);
    EXPECT_EQ(out.mode, ControlMode::following);
    return out.desired_speed_mps;
  };
  const double good = desired_at(0.02);
  const double mid = desired_at(0.5 * (c.grip.sigma_good_m + c.grip.sigma_poor_m));
  const double poor = desired_at(5.0);
  EXPECT_GE(good, std::sqrt(0.8 * 1.3 * kG * r) * 0.97);
  EXPECT_NEAR(poor / good, std::sqrt(c.grip.poor_fraction), 1e-9);
  EXPECT_NEAR(mid / good, std::sqrt(0.5 * (1.0 + c.grip.poor_fraction)), 1e-9);
}

}  // namespace
}  // namespace fsae::control
