#include "control/control_step.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rt/alloc_guard.hpp"
#include "tests/control/control_step_util.hpp"

namespace fsae::control {
namespace {

using supervision::emergency_estimate_stale;
using supervision::emergency_fence_post;
using supervision::emergency_invalid_input;
using supervision::emergency_sensor_stale;
using test::healthy;
using test::kMs;

struct Fixture : ::testing::Test {
  ControlConfig c = test::default_config();
  std::unique_ptr<PreparedMap> pm = test::north_route(10, c);
  ControlState s;
  std::int64_t now = 1'000 * kMs;

  ControlOutput step(ControlInput in) {
    now += 10 * kMs;
    in.now_ns = now;
    if (in.estimate.stamp_ns == 0) in.estimate.stamp_ns = now;
    return control_step(c, *pm, s, in);
  }
  ControlOutput step_at(map::EnuPoint at, double speed = 3.0) {
    ControlInput in = healthy(now + 10 * kMs, at, speed);
    return step(in);
  }
};

using ControlStepTest = Fixture;

TEST_F(ControlStepTest, StartsOnARisingEngageAndDrives) {
  ControlInput in = healthy(0, {0, 0});
  in.engage = false;
  EXPECT_EQ(step(in).mode, ControlMode::idle);
  EXPECT_EQ(step(in).command.brake, c.hold_brake_fraction) << "idle holds the brake";
  const ControlOutput out = step_at({0, 0}, 0.0);
  EXPECT_EQ(out.mode, ControlMode::following);
  EXPECT_GT(out.desired_speed_mps, 0.0);
  EXPECT_FALSE(out.emergency_request);
}

TEST_F(ControlStepTest, NoThrottleUnlessTheSafetyStateIsDriving) {
  ControlInput in = healthy(0, {0, 0}, 0.0);
  in.gate.driving_allowed = false;
  for (int i = 0; i < 300; ++i) {
    const ControlOutput out = step(in);
    EXPECT_EQ(out.mode, ControlMode::following);
    EXPECT_EQ(out.command.throttle, 0.0);
    EXPECT_EQ(out.command.brake, c.hold_brake_fraction) << "standing: the hold brake";
  }
  in.gate.driving_allowed = true;
  double throttle = 0.0;
  for (int i = 0; i < 100; ++i) throttle = step(in).command.throttle;
  EXPECT_GT(throttle, 0.0) << "Driving: the throttle comes in";
  in.gate.driving_allowed = false;
  EXPECT_EQ(step(in).command.throttle, 0.0) << "revoked: cut at once, not ramped";
}

TEST_F(ControlStepTest, FencePostTooCloseIsALatchedEmergency) {
  pm->map.fence_posts[0] = {2.0, 3.0};
  pm->map.fence_count = 1;
  (void)step_at({0, 0});
  ASSERT_EQ(s.mode, ControlMode::following);
  // 2.75 m (written again here): just outside, then just inside.
  ControlOutput out = step_at({2.0 - 2.76, 3.0});
  EXPECT_FALSE(out.emergency_request);
  out = step_at({2.0 - 2.74, 3.0});
  EXPECT_TRUE(out.emergency_request);
  EXPECT_EQ(out.emergency_reasons, emergency_fence_post);
  EXPECT_EQ(out.command.brake, 1.0);
  EXPECT_EQ(out.command.throttle, 0.0);
  // Driving away does not clear it, and no timer does either (the original released after 2 s).
  for (int i = 0; i < 1000; ++i) out = step_at({-20, 0}, 0.0);
  EXPECT_TRUE(out.emergency_request);
  EXPECT_EQ(out.command.brake, 1.0);
  // The operator disengages: the request ends, the brake stays on (hold).
  ControlInput off = healthy(0, {-20, 0});
  off.engage = false;
  out = step(off);
  EXPECT_EQ(out.mode, ControlMode::holding);
  EXPECT_FALSE(out.emergency_request);
  EXPECT_EQ(out.command.brake, c.hold_brake_fraction);
}

TEST_F(ControlStepTest, StaleEstimateBoundaryAndStaleSensors) {
  (void)step_at({0, 0});
  ControlInput in = healthy(0, {0, 0}, 3.0);
  // 0.25 s age limit (written again here).
  in.estimate.stamp_ns = now + 10 * kMs - 240 * kMs;
  EXPECT_FALSE(step(in).emergency_request);
  in.estimate.stamp_ns = now + 10 * kMs - 260 * kMs;
  ControlOutput out = step(in);
  EXPECT_TRUE(out.emergency_request);
  EXPECT_EQ(out.emergency_reasons, emergency_estimate_stale);

  ControlState fresh;
  s = fresh;
  (void)step_at({0, 0});
  in = healthy(0, {0, 0}, 3.0);
  in.sensors.imu_stale = true;
  out = step(in);
  EXPECT_EQ(out.emergency_reasons, emergency_sensor_stale);

  s = fresh;
  (void)step_at({0, 0});
  in = healthy(0, {0, 0}, 3.0);
  in.estimate.stale = true;
  EXPECT_EQ(step(in).emergency_reasons, emergency_estimate_stale);

  s = fresh;
  (void)step_at({0, 0});
  in = healthy(0, {NAN, 0}, 3.0);
  EXPECT_EQ(step(in).emergency_reasons & emergency_invalid_input, emergency_invalid_input);
}

TEST_F(ControlStepTest, RefusesToStartOnStaleInputWithoutAnEmergency) {
  ControlInput in = healthy(0, {0, 0});
  in.sensors.gps_stale = true;
  const ControlOutput out = step(in);
  EXPECT_EQ(out.mode, ControlMode::idle);
  EXPECT_FALSE(out.emergency_request);
  EXPECT_EQ(out.causes_now, emergency_sensor_stale);
  EXPECT_EQ(out.command.throttle, 0.0);
}

TEST_F(ControlStepTest, EndOfMapStopsAndHoldsTheBrakeForever) {
  (void)step_at({0, 0});
  // Jump along the route: each waypoint reached in turn.
  ControlOutput out;
  for (std::size_t i = 0; i < pm->map.waypoint_count; ++i)
    out = step_at(pm->map.waypoints[i].pos, 3.0);
  EXPECT_TRUE(out.finished);
  EXPECT_EQ(out.mode, ControlMode::stopping);
  EXPECT_EQ(out.command.throttle, 0.0);
  // Slowing: brake until stopped, then the hold brake, for ten simulated minutes.
  double speed = 3.0;
  for (int i = 0; i < 200 && out.mode == ControlMode::stopping; ++i) {
    out = step_at(pm->map.waypoints[9].pos, speed);
    speed = std::max(0.0, speed - 0.05);
  }
  ASSERT_EQ(out.mode, ControlMode::holding);
  for (int i = 0; i < 60'000; ++i) {
    out = step_at(pm->map.waypoints[9].pos, 0.0);
    ASSERT_GE(out.command.brake, c.hold_brake_fraction) << "released after " << i * 10 << " ms";
    ASSERT_EQ(out.command.throttle, 0.0);
  }
  // Holding still watches its inputs: a stale low-level link is an emergency; a fence post
  // beside the stopped car is not.
  pm->map.fence_posts[0] = pm->map.waypoints[9].pos;
  pm->map.fence_count = 1;
  out = step_at(pm->map.waypoints[9].pos, 0.0);
  EXPECT_EQ(out.mode, ControlMode::holding);
  ControlInput stale = healthy(0, pm->map.waypoints[9].pos);
  stale.sensors.lowlevel_stale = true;
  out = step(stale);
  EXPECT_TRUE(out.emergency_request);
  EXPECT_EQ(out.emergency_reasons, emergency_sensor_stale);
  pm->map.fence_count = 0;
  // A new run starts only on a new rising edge.
  ControlInput off = healthy(0, {0, 0});
  off.engage = false;
  (void)step(off);
  EXPECT_EQ(step_at({0, 0}).mode, ControlMode::following);
}

TEST_F(ControlStepTest, DisengageStopsUnderControl) {
  (void)step_at({0, 0}, 5.0);
  ControlInput in = healthy(0, {0, 2}, 5.0);
  in.engage = false;
  const ControlOutput out = step(in);
  EXPECT_EQ(out.mode, ControlMode::stopping);
  EXPECT_EQ(out.command.throttle, 0.0);
  EXPECT_FALSE(out.emergency_request);
}

TEST_F(ControlStepTest, StoppingBrakesBelowTheDeadBandUntilStopped) {
  (void)step_at({0, 0}, 1.0);
  ControlInput in = healthy(0, {0, 2}, 0.25);  // above the 0.2 m/s stop, inside the 0.3 dead band
  in.engage = false;
  ControlOutput out = step(in);
  EXPECT_EQ(out.mode, ControlMode::stopping);
  EXPECT_GT(out.command.brake, 0.0);
  for (int i = 0; i < 100; ++i) out = step(in);
  EXPECT_GT(out.command.brake, 0.02) << "the integral holds it on while the car still rolls";
  in.estimate.speed_mps = 0.19;
  out = step(in);
  EXPECT_EQ(out.mode, ControlMode::holding);
  EXPECT_GE(out.command.brake, c.hold_brake_fraction);
}

TEST_F(ControlStepTest, AMapShortenedUnderARunningCarEndsTheRun) {
  (void)step_at({0, 0});
  for (std::size_t i = 0; i < 6; ++i) (void)step_at(pm->map.waypoints[i].pos, 3.0);
  ASSERT_EQ(s.progress.next, 6U);
  pm->map.waypoint_count = 3;
  const ControlOutput out = step_at(pm->map.waypoints[5].pos, 3.0);
  EXPECT_EQ(out.mode, ControlMode::stopping);
  EXPECT_EQ(out.command.throttle, 0.0);
}

TEST_F(ControlStepTest, EmptyMapNeverStarts) {
  pm->map.waypoint_count = 0;
  EXPECT_EQ(step_at({0, 0}).mode, ControlMode::idle);
}

TEST_F(ControlStepTest, AStepMakesNoHeapCalls) {
  ASSERT_TRUE(rt::alloc_counting_active());
  pm->map.fence_posts[0] = {50.0, 0.0};
  pm->map.fence_count = 1;
  (void)step_at({0, 0});
  const rt::HeapCalls before = rt::thread_heap_calls();
  std::uint64_t steps = 0;
  for (int i = 0; i < 2000; ++i) {
    const double north = 0.05 * i;
    (void)step_at({0.3 * std::sin(0.1 * i), north}, 5.0);
    ++steps;
  }
  c.lateral = LateralController::stanley;
  for (int i = 0; i < 200; ++i) (void)step_at({0.5, 1.0}, 5.0);
  c.lateral = LateralController::lqr;
  for (int i = 0; i < 200; ++i) (void)step_at({0.5, 1.0 + 0.05 * i}, 5.0);
  const rt::HeapCalls d = rt::thread_heap_calls() - before;
  EXPECT_EQ(d.total(), 0U) << "over " << steps + 400 << " steps";
}

}  // namespace
}  // namespace fsae::control
