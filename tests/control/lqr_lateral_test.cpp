// The LQR lateral controller: its gain table (finite, stabilising, continuous in speed), the
// steady-state feed-forward, the closed loop on the linear model, its conventions and its
// real-time contract (non-finite input holds, no heap call per step).
#include "control/controllers/lqr_lateral.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "control/control_params.hpp"
#include "control/controllers/lqr_design.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::control::controllers {
namespace {

// The model and design as make_control_config builds them from the defaults, written again here
// (the simulator's car: 325 kg, 160 kg m^2, 22 / 26 kN/rad, 1.6 m wheelbase, centre of mass
// 0.86 m behind the front axle, servo 0.08 s; lock 24 deg, 4 locks/s).
constexpr LqrModel kModel{325, 160, 22000, 26000, 1.6, 0.86, 0.08};
constexpr double kLock_rad = 24.0 * std::numbers::pi / 180.0;

LqrDesign default_design() {
  const LqrParams p = lqr_section().defaults();
  return {kModel,
          {p.lateral_error_m, p.lateral_rate_mps, p.heading_error_rad, p.heading_rate_radps,
           p.steer_rad, p.steer_lateral_accel_mps2},
          1.0,
          11.0,
          1.0,
          0.01,
          kLock_rad,
          4.0};
}

const LqrConfig& designed() {
  static const LqrConfig c = [] {
    LqrConfig out;
    const LqrDesignResult r = design_lqr(default_design(), out);
    EXPECT_TRUE(r.error.empty()) << r.error;
    out.max_approach_rad = lqr_section().defaults().max_approach_rad;
    return out;
  }();
  return c;
}

TEST(ControlLqr, DefaultsDesignATableFromTheFirstSpeedToBeyondTheTopSpeed) {
  const LqrConfig& c = designed();
  ASSERT_EQ(c.count, 11U);  // 1, 2, .. 11 m/s
  EXPECT_DOUBLE_EQ(c.table[0].speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(c.table[10].speed_mps, 11.0);
  // make_control_config does the same from the shipped parameters (top speed 10 m/s + a step).
  ControlConfig cc;
  ASSERT_TRUE(make_control_config(default_control_params(), cc).ok());
  ASSERT_EQ(cc.lqr.count, 11U);
  for (std::size_t j = 0; j < kLqrStates; ++j)
    EXPECT_DOUBLE_EQ(cc.lqr.table[4].k[j], c.table[4].k[j]);
}

// Every speed of the table: finite gains, every closed-loop eigenvalue inside the unit circle.
TEST(ControlLqr, GainsAreFiniteAndStabiliseTheModelAtEveryTableSpeed) {
  LqrDesign d = default_design();
  d.max_speed_mps = 25.0;  // the top of control.speed's range
  LqrConfig c;
  const LqrDesignResult r = design_lqr(d, c);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(c.count, 25U);
  for (std::size_t i = 0; i < c.count; ++i) {
    const LqrGainPoint& g = c.table[i];
    const LqrDiscreteModel m = lqr_discrete_model(kModel, g.speed_mps, 0.01);
    Eigen::Matrix<double, 1, int{kLqrStates}> k;
    for (std::size_t j = 0; j < kLqrStates; ++j) {
      ASSERT_TRUE(std::isfinite(g.k[j])) << g.speed_mps << " m/s, gain " << j;
      k(0, static_cast<Eigen::Index>(j)) = g.k[j];
    }
    const double radius = (m.a - m.b * k).eigenvalues().cwiseAbs().maxCoeff();
    EXPECT_LT(radius, 1.0) << g.speed_mps << " m/s";
    // Left of the path (e1 > 0) steers right (u < 0 in the model's left-positive frame).
    EXPECT_GT(g.k[0], 0.0) << g.speed_mps << " m/s";
  }
  // Between table speeds the interpolated gains stabilise the model too.
  for (double v = 1.5; v < 25.0; v += 1.0) {
    const LqrGainPoint g = lqr_gains_at(c, v);
    Eigen::Matrix<double, 1, int{kLqrStates}> k;
    for (std::size_t j = 0; j < kLqrStates; ++j) k(0, static_cast<Eigen::Index>(j)) = g.k[j];
    const LqrDiscreteModel m = lqr_discrete_model(kModel, v, 0.01);
    EXPECT_LT((m.a - m.b * k).eigenvalues().cwiseAbs().maxCoeff(), 1.0) << v << " m/s";
  }
}

// The exact discretisation agrees with the continuous model integrated in fine steps.
TEST(ControlLqr, DiscreteModelMatchesTheContinuousOneIntegrated) {
  for (const double v : {2.0, 10.0, 20.0}) {
    const LqrDiscreteModel cm = lqr_continuous_model(kModel, v);
    const LqrDiscreteModel dm = lqr_discrete_model(kModel, v, 0.01);
    LqrVector x;
    x << 0.3, -0.2, 0.05, 0.1, 0.02;
    const double u = -0.04, yaw = 0.3;
    LqrVector y = x;
    for (int i = 0; i < 10000; ++i) y += 1e-6 * (cm.a * y + cm.b * u + cm.e * yaw);
    const LqrVector z = dm.a * x + dm.b * u + dm.e * yaw;
    EXPECT_LT((y - z).norm(), 1e-5 * (1.0 + y.norm())) << v << " m/s";
  }
}

// The feed-forward's steady state is an equilibrium of the model on a constant curve: the
// understeer gradient and the sideslip are right.
TEST(ControlLqr, FeedForwardIsTheModelsSteadyStateOnACurve) {
  const LqrConfig& c = designed();
  for (const double v : {2.0, 6.0, 10.0}) {
    const LqrGainPoint g = lqr_gains_at(c, v);
    const double k_1pm = 0.1;  // left-positive, radius 10 m
    const LqrDiscreteModel m = lqr_continuous_model(kModel, v);
    LqrVector x;
    x << 0, 0, g.heading_per_curvature_rad_m * k_1pm, 0, g.steer_per_curvature_rad_m * k_1pm;
    const LqrVector dx = m.a * x + m.b * x(4) + m.e * (v * k_1pm);
    EXPECT_LT(dx.norm(), 1e-9) << v << " m/s";
  }
  // Slow, it is the kinematic steer: atan(L k) ~ L k.
  EXPECT_NEAR(c.table[0].steer_per_curvature_rad_m, 1.6, 0.01);
}

struct Plant {
  LqrVector x = LqrVector::Zero();  // e1, e1 rate, e2, e2 rate, road wheel (left positive)
};

// The linear model integrated in 0.5 ms steps, the controller at 100 Hz seeing only what the
// car's estimate gives (position, heading, speed, yaw rate), right-positive as in the car.
double drive_linear(const LqrConfig& c, double v, double curvature_right_1pm, double e1_0_m,
                    double seconds, double* settled_max_m) {
  const LqrDiscreteModel m = lqr_continuous_model(kModel, v);
  Plant p;
  p.x(0) = e1_0_m;
  LqrState s;
  const double path_heading_rad = 0.05;  // across north: the wrap must not matter
  const double k_left = -curvature_right_1pm;
  double last_max = 0.0;
  const int steps = static_cast<int>(seconds * 100.0);
  for (int i = 0; i < steps; ++i) {
    LqrInput in;
    in.path_heading_rad = path_heading_rad;
    in.path_curvature_1pm = curvature_right_1pm;
    in.feedforward_curvature_1pm = curvature_right_1pm;
    in.heading_rad = path_heading_rad - p.x(2);
    in.yaw_rate_radps = -(p.x(3) + v * k_left);
    in.cross_track_m = p.x(0);
    in.speed_mps = v;
    const double out = lqr_step(c, s, in, 0.01);
    const double u = -out * c.max_steer_angle_rad;
    for (int j = 0; j < 20; ++j) p.x += 5e-4 * (m.a * p.x + m.b * u + m.e * (v * k_left));
    if (i >= steps - 100) last_max = std::max(last_max, std::fabs(p.x(0)));
  }
  if (settled_max_m != nullptr) *settled_max_m = last_max;
  return p.x(0);
}

TEST(ControlLqr, ClosedLoopOnTheLinearModelConvergesFromAnOffsetAtSeveralSpeeds) {
  LqrDesign d = default_design();
  d.max_speed_mps = 20.0;
  LqrConfig c;
  ASSERT_TRUE(design_lqr(d, c).error.empty());
  c.max_approach_rad = lqr_section().defaults().max_approach_rad;
  for (const double v : {2.0, 5.0, 10.0, 15.0, 20.0}) {
    double last_s_max = 0.0;
    (void)drive_linear(c, v, 0.0, 1.0, 8.0, &last_s_max);
    EXPECT_LT(last_s_max, 0.01) << v << " m/s, 1 m offset, straight";
    (void)drive_linear(c, v, 0.0, -1.0, 8.0, &last_s_max);
    EXPECT_LT(last_s_max, 0.01) << v << " m/s, -1 m offset, straight";
    // On a curve the feed-forward leaves the feedback nothing to hold: no standing error.
    const double k = std::min(0.1, 6.0 / (v * v));  // within 6 m/s^2
    (void)drive_linear(c, v, k, 0.5, 8.0, &last_s_max);
    EXPECT_LT(last_s_max, 0.01) << v << " m/s, right curve " << k << " 1/m";
    (void)drive_linear(c, v, -k, 0.5, 8.0, &last_s_max);
    EXPECT_LT(last_s_max, 0.01) << v << " m/s, left curve";
  }
}

TEST(ControlLqr, InterpolationIsContinuousAndHitsTheTable) {
  const LqrConfig& c = designed();
  for (std::size_t i = 0; i < c.count; ++i) {
    const LqrGainPoint g = lqr_gains_at(c, c.table[i].speed_mps);
    for (std::size_t j = 0; j < kLqrStates; ++j) EXPECT_NEAR(g.k[j], c.table[i].k[j], 1e-12);
  }
  // The largest gain change between neighbouring table speeds bounds every change over a
  // sliver of speed: no jump anywhere, including across table speeds and at the ends.
  double largest = 0.0;
  for (std::size_t i = 0; i + 1 < c.count; ++i) {
    for (std::size_t j = 0; j < kLqrStates; ++j) {
      largest = std::max(largest, std::fabs(c.table[i + 1].k[j] - c.table[i].k[j]));
    }
  }
  const double dv = 1e-4;
  for (double v = 0.0; v < 12.0; v += 0.01) {
    const LqrGainPoint a = lqr_gains_at(c, v), b = lqr_gains_at(c, v + dv);
    for (std::size_t j = 0; j < kLqrStates; ++j) {
      ASSERT_LE(std::fabs(b.k[j] - a.k[j]), largest * dv / 1.0 + 1e-12) << v << " m/s, " << j;
    }
  }
  const LqrGainPoint mid = lqr_gains_at(c, 3.5);
  EXPECT_NEAR(mid.k[0], 0.5 * (c.table[2].k[0] + c.table[3].k[0]), 1e-12);
}

LqrInput straight(double cross_track_m, double speed_mps) {
  LqrInput in;
  in.cross_track_m = cross_track_m;
  in.speed_mps = speed_mps;
  return in;
}

TEST(ControlLqr, ConventionsMatchStanley) {
  const LqrConfig& c = designed();
  LqrState s;
  EXPECT_EQ(lqr_step(c, s, straight(0.0, 5.0), 0.01), 0.0) << "on the path, aligned";
  LqrState l;
  EXPECT_GT(lqr_step(c, l, straight(0.5, 5.0), 0.01), 0.0) << "left of the path steers right";
  LqrState r;
  EXPECT_LT(lqr_step(c, r, straight(-0.5, 5.0), 0.01), 0.0);
  // Path to the right of the heading, across north: steer right.
  LqrInput h = straight(0.0, 5.0);
  h.path_heading_rad = 0.05;
  h.heading_rad = 2 * std::numbers::pi - 0.05;
  LqrState hs;
  EXPECT_GT(lqr_step(c, hs, h, 0.01), 0.0);
  // A right curve, on it and turning at its rate: the feed-forward steers right, and the terms
  // add up to the command.
  LqrInput k = straight(0.0, 5.0);
  k.path_curvature_1pm = 0.1;
  k.feedforward_curvature_1pm = 0.1;
  k.yaw_rate_radps = 0.5;
  LqrState ks;
  LqrConfig unlimited = c;
  unlimited.rate_limit_per_s = 0.0;
  const double out = lqr_step(unlimited, ks, k, 0.01);
  EXPECT_GT(ks.feedforward_term_rad, 0.0);
  EXPECT_GT(out, 0.0);
  const double sum = ks.feedforward_term_rad + ks.lateral_term_rad + ks.lateral_rate_term_rad +
                     ks.heading_term_rad + ks.heading_rate_term_rad + ks.servo_term_rad;
  EXPECT_NEAR(out, std::clamp(sum / c.max_steer_angle_rad, -1.0, 1.0), 1e-12);
  // The feed-forward's weight scales it; 0 leaves the feedback alone.
  LqrConfig none = unlimited;
  none.feedforward_gain = 0.0;
  LqrState ns;
  (void)lqr_step(none, ns, k, 0.01);
  EXPECT_EQ(ns.feedforward_term_rad, 0.0);
  LqrConfig half = unlimited;
  half.feedforward_gain = 0.5;
  LqrState hs2;
  (void)lqr_step(half, hs2, k, 0.01);
  EXPECT_NEAR(hs2.feedforward_term_rad, 0.5 * ks.feedforward_term_rad, 1e-12);
  // Limits: full lock at most, and the rate limit (4 locks/s) per step; a large offset is closed
  // at the bounded approach heading, so asks less than full lock.
  LqrInput across = straight(0.0, 5.0);
  across.path_heading_rad = -1.5;  // the path runs 1.5 rad left of the car
  LqrState big;
  EXPECT_NEAR(lqr_step(c, big, across, 0.01), -0.04, 1e-12);
  for (int i = 0; i < 100; ++i) (void)lqr_step(c, big, across, 0.01);
  EXPECT_EQ(big.output, -1.0);
  LqrState far;
  for (int i = 0; i < 100; ++i) (void)lqr_step(c, far, straight(-20.0, 5.0), 0.01);
  const LqrGainPoint g5 = lqr_gains_at(c, 5.0);
  EXPECT_NEAR(far.lateral_term_rad, -c.max_approach_rad * g5.k[2], 1e-9);
}

TEST(ControlLqr, ANonFiniteInputHoldsTheLastOutput) {
  const LqrConfig& c = designed();
  LqrState s;
  const double held = lqr_step(c, s, straight(0.4, 5.0), 0.01);
  ASSERT_NE(held, 0.0);
  const LqrState before = s;
  for (int field = 0; field < 7; ++field) {
    for (const double bad : {NAN, INFINITY, -INFINITY}) {
      LqrInput in = straight(0.4, 5.0);
      double* f[] = {&in.path_heading_rad,         &in.path_curvature_1pm, &in.heading_rad,
                     &in.yaw_rate_radps,           &in.cross_track_m,      &in.speed_mps,
                     &in.feedforward_curvature_1pm};
      *f[field] = bad;
      EXPECT_EQ(lqr_step(c, s, in, 0.01), held) << "field " << field << " = " << bad;
      EXPECT_EQ(s.servo_model_rad, before.servo_model_rad) << "field " << field;
    }
  }
  // A table that was never designed steers nothing new either.
  LqrState empty;
  empty.output = 0.3;
  EXPECT_EQ(lqr_step(LqrConfig{}, empty, straight(1.0, 5.0), 0.01), 0.3);
}

TEST(ControlLqr, AStepMakesNoHeapCalls) {
  ASSERT_TRUE(rt::alloc_counting_active());
  const LqrConfig& c = designed();
  LqrState s;
  (void)lqr_step(c, s, straight(0.1, 5.0), 0.01);
  const rt::HeapCalls before = rt::thread_heap_calls();
  for (int i = 0; i < 5000; ++i) {
    LqrInput in = straight(0.3 * std::sin(0.01 * i), 0.004 * i);
    in.path_curvature_1pm = 0.05 * std::cos(0.02 * i);
    in.feedforward_curvature_1pm = in.path_curvature_1pm;
    (void)lqr_step(c, s, in, 0.01);
  }
  EXPECT_EQ((rt::thread_heap_calls() - before).total(), 0U);
}

TEST(ControlLqr, ATableTooLongForItsCapacityIsRefusedNamingTheKey) {
  LqrDesign d = default_design();
  d.speed_step_mps = 0.1;
  d.max_speed_mps = 25.0;
  LqrConfig c;
  const std::string e = design_lqr(d, c).error;
  EXPECT_NE(e.find("control.lqr.speed_step_mps"), std::string::npos) << e;
  EXPECT_EQ(c.count, 0U);
}

}  // namespace
}  // namespace fsae::control::controllers
