#include "control/controllers/pid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::controllers {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr PidConfig kSteer{1.5, 0.5, 0.1, -1.0, 1.0, 0.0};

TEST(ControlPid, ZeroErrorGivesZeroOutput) {
  // The original's mbed PID gave full left lock here (research/original-system.md §5.2).
  HeadingPidState s;
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(heading_pid_step(kSteer, s, 1.0, 1.0, 0.01), 0.0);
  }
  PidState p;
  EXPECT_EQ(pid_step(kSteer, p, 0.0, 0.0, 0.01), 0.0);
}

TEST(ControlPid, HeadingErrorWrapsTheShortWayAcrossNorthAndSouth) {
  HeadingPidState s;
  // Bearing 179 deg, heading -179 deg: 2 deg to the left, not 358 to the right.
  const double out = heading_pid_step(kSteer, s, 179 * kDeg, -179 * kDeg, 0.01);
  EXPECT_LT(out, 0.0);
  EXPECT_NEAR(out, 1.5 * -2 * kDeg + 0.5 * -2 * kDeg * 0.01, 1e-12);
  HeadingPidState n;
  EXPECT_GT(heading_pid_step(kSteer, n, 1 * kDeg, 359 * kDeg, 0.01), 0.0);
  EXPECT_NEAR(wrap_pi(M_PI), -M_PI, 1e-12);
  EXPECT_NEAR(wrap_pi(-M_PI - 0.1), M_PI - 0.1, 1e-12);
  EXPECT_NEAR(wrap_pi(7 * M_PI + 0.25), -M_PI + 0.25, 1e-9);
}

TEST(ControlPid, DerivativeIsOnTheMeasurementSoASetpointStepDoesNotKick) {
  const PidConfig c{0.0, 0.0, 2.0, -1.0, 1.0, 0.0};
  HeadingPidState s;
  (void)heading_pid_step(c, s, 0.0, 0.0, 0.01);
  EXPECT_EQ(heading_pid_step(c, s, 0.5, 0.0, 0.01), 0.0) << "bearing stepped, heading still";
  // Heading moving right at 0.1 rad/s: the derivative opposes it.
  EXPECT_NEAR(heading_pid_step(c, s, 0.5, 0.001, 0.01), -2.0 * 0.1, 1e-9);
  // Crossing north (pi to -pi) is a small rate, not a 2 pi spike.
  HeadingPidState w;
  (void)heading_pid_step(c, w, 0.0, M_PI - 0.0005, 0.01);
  EXPECT_NEAR(heading_pid_step(c, w, 0.0, -M_PI + 0.0005, 0.01), -2.0 * 0.1, 1e-6);
}

TEST(ControlPid, AntiWindupRecoversAsSoonAsTheErrorReverses) {
  const PidConfig c{1.0, 5.0, 0.0, -1.0, 1.0, 0.0};
  PidState s;
  for (int i = 0; i < 1000; ++i) (void)pid_step(c, s, 2.0, 0.0, 0.01);  // 10 s pegged at +1
  EXPECT_EQ(s.output, 1.0);
  EXPECT_LE(s.integral, 1.0) << "the integral stopped growing while saturated";
  // Error reverses: a wound-up integral (2 * 5 * 10 = 100) would hold the output at +1 for
  // seconds; here it leaves the limit within 0.2 s.
  int steps = 0;
  while (pid_step(c, s, -0.5, 0.0, 0.01) >= 1.0 && steps < 1000) ++steps;
  EXPECT_LT(steps, 20);
}

TEST(ControlPid, OutputAndRateLimits) {
  const PidConfig c{10.0, 0.0, 0.0, -0.5, 0.7, 2.0};
  PidState s;
  // Rate 2/s at 10 ms: 0.02 per step (limits written again here).
  EXPECT_NEAR(pid_step(c, s, 1.0, 0.0, 0.01), 0.02, 1e-12);
  for (int i = 0; i < 100; ++i) (void)pid_step(c, s, 1.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(s.output, 0.7);
  EXPECT_NEAR(pid_step(c, s, -1.0, 0.0, 0.01), 0.68, 1e-12);
  for (int i = 0; i < 200; ++i) (void)pid_step(c, s, -1.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(s.output, -0.5);
  const double held = s.output;
  EXPECT_EQ(pid_step(c, s, 1.0, 0.0, 0.0), held) << "dt 0 holds";
  EXPECT_EQ(pid_step(c, s, NAN, 0.0, 0.01), held) << "NaN holds";
}

constexpr BrakePidConfig kBrake{{0.3, 0.2, 0.0, 0.0, 1.0, 0.0}, 0.3};

TEST(ControlPid, BrakeActsOnlyOnOverspeed) {
  BrakePidState s;
  // At, under and just inside the 0.3 m/s deadband: released.
  EXPECT_EQ(brake_pid_step(kBrake, s, 5.0, 5.0, 0.01), 0.0);
  EXPECT_EQ(brake_pid_step(kBrake, s, 5.0, 2.0, 0.01), 0.0);
  EXPECT_EQ(brake_pid_step(kBrake, s, 5.0, 5.29, 0.01), 0.0);
  EXPECT_GT(brake_pid_step(kBrake, s, 5.0, 5.31, 0.01), 0.0);
  for (int i = 0; i < 100; ++i) (void)brake_pid_step(kBrake, s, 5.0, 7.0, 0.01);
  EXPECT_GT(s.pid.output, 0.5);
  // Speeds match: released at once, integral cleared (no brake left over).
  EXPECT_EQ(brake_pid_step(kBrake, s, 5.0, 5.0, 0.01), 0.0);
  EXPECT_EQ(s.pid.integral, 0.0);
}

// A first-order car: a = 3 throttle - 0.3 v. The incremental PID must settle on the throttle
// that holds the speed (0.1 v), which is not zero: the reason the paper made it incremental.
TEST(ControlPid, IncrementalThrottleConvergesOnANonZeroThrottle) {
  const PidConfig c{0.15, 0.12, 0.0, 0.0, 1.0, 1.0};
  ThrottlePidState s;
  double v = 0.0;
  for (int i = 0; i < 6000; ++i) {  // 60 s at 100 Hz
    const double u = throttle_pid_step(c, s, 5.0, v, 0.01);
    v += (3.0 * u - 0.3 * v) * 0.01;
  }
  EXPECT_NEAR(v, 5.0, 0.05);
  EXPECT_NEAR(s.throttle, 0.5, 0.01);
  // Zero error: no change.
  const double before = s.throttle;
  EXPECT_NEAR(throttle_pid_step(c, s, v, v, 0.01), before, 1e-3);
}

TEST(ControlPid, ThrottleIsBoundedAndItsRateLimited) {
  const PidConfig c{5.0, 5.0, 0.0, 0.0, 0.8, 1.0};
  ThrottlePidState s;
  EXPECT_NEAR(throttle_pid_step(c, s, 10.0, 0.0, 0.01), 0.01, 1e-12);
  for (int i = 0; i < 500; ++i) (void)throttle_pid_step(c, s, 10.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(s.throttle, 0.8);
  for (int i = 0; i < 500; ++i) (void)throttle_pid_step(c, s, 0.0, 10.0, 0.01);
  EXPECT_DOUBLE_EQ(s.throttle, 0.0) << "never negative: braking is the brake loop's job";
}

}  // namespace
}  // namespace fsae::control::controllers
