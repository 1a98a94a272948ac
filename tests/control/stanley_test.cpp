#include "control/controllers/stanley.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fsae::control::controllers {
namespace {

// k 1/s, softening 1 m/s, lock 0.42 rad, no rate limit, heading gain 1, no damping, no
// feed-forward.
constexpr StanleyConfig kC{1.0, 1.0, 0.42, 0.0, 1.0, 0.0, 1.6, 0.0};

LateralInput at(double path_heading_rad, double heading_rad, double cross_track_m,
                double speed_mps) {
  LateralInput in;
  in.path_heading_rad = path_heading_rad;
  in.heading_rad = heading_rad;
  in.cross_track_m = cross_track_m;
  in.speed_mps = speed_mps;
  return in;
}

TEST(ControlStanley, OnThePathAndAlignedSteersStraight) {
  StanleyState s;
  EXPECT_EQ(stanley_step(kC, s, at(0.3, 0.3, 0.0, 5.0), 0.01), 0.0);
}

TEST(ControlStanley, LeftOfThePathSteersRightAndTheTermsAddUp) {
  StanleyState s;
  const double out = stanley_step(kC, s, at(0.0, 0.0, 1.0, 4.0), 0.01);
  EXPECT_GT(out, 0.0);
  EXPECT_NEAR(s.cross_track_term_rad, std::atan2(1.0, 1.0 + 4.0), 1e-12);
  EXPECT_NEAR(out, std::atan2(1.0, 5.0) / 0.42, 1e-12);
  StanleyState r;
  EXPECT_LT(stanley_step(kC, r, at(0.0, 0.0, -1.0, 4.0), 0.01), 0.0);
  // Heading error: path to the right of the car's heading (across north) gives a right steer.
  StanleyState h;
  (void)stanley_step(kC, h, at(0.05, 2 * M_PI - 0.05, 0.0, 4.0), 0.01);
  EXPECT_NEAR(h.heading_term_rad, 0.1, 1e-9);
  StanleyConfig half = kC;
  half.heading_gain = 0.5;
  (void)stanley_step(half, h, at(0.05, 2 * M_PI - 0.05, 0.0, 4.0), 0.01);
  EXPECT_NEAR(h.heading_term_rad, 0.05, 1e-9);
}

// On a right-hand curve of radius 10 m, on the path and aligned, turning at the curve's own
// rate: the steer is the curve's steady-state angle atan(1.6 / 10), and nothing else.
TEST(ControlStanley, FeedForwardHoldsACurveAndDampingActsOnlyBeyondItsRate) {
  StanleyConfig c = kC;
  c.feedforward_gain = 1.0;
  c.yaw_rate_gain_s = 0.2;
  LateralInput in = at(1.0, 1.0, 0.0, 5.0);
  in.path_curvature_1pm = 0.1;
  in.yaw_rate_radps = 5.0 * 0.1;
  StanleyState s;
  EXPECT_NEAR(stanley_step(c, s, in, 0.01), std::atan(0.16) / 0.42, 1e-12);
  EXPECT_NEAR(s.yaw_damping_term_rad, 0.0, 1e-12);
  // Turning right 0.1 rad/s faster than the curve: 0.2 s x 0.1 rad/s less right steer.
  in.yaw_rate_radps += 0.1;
  (void)stanley_step(c, s, in, 0.01);
  EXPECT_NEAR(s.yaw_damping_term_rad, -0.02, 1e-12);
  // A left-hand curve steers left.
  in.path_curvature_1pm = -0.1;
  in.yaw_rate_radps = -0.5;
  EXPECT_LT(stanley_step(c, s, in, 0.01), 0.0);
}

TEST(ControlStanley, SaturatesAndRateLimits) {
  StanleyState s;
  EXPECT_EQ(stanley_step(kC, s, at(1.5, 0.0, 10.0, 0.0), 0.01), 1.0);
  StanleyConfig limited = kC;
  limited.rate_limit_per_s = 2.0;
  StanleyState l;
  EXPECT_NEAR(stanley_step(limited, l, at(1.5, 0.0, 10.0, 0.0), 0.01), 0.02, 1e-12);
  EXPECT_NEAR(stanley_step(limited, l, at(1.5, 0.0, NAN, 0.0), 0.01), 0.02, 1e-12) << "NaN holds";
  LateralInput bad = at(1.5, 0.0, 1.0, 0.0);
  bad.yaw_rate_radps = NAN;
  EXPECT_NEAR(stanley_step(limited, l, bad, 0.01), 0.02, 1e-12) << "NaN yaw rate holds";
}

}  // namespace
}  // namespace fsae::control::controllers
