// The paper's heading fusion: weight table, zero GPS weight at low speed, the blend across
// north, interpolation between fixes by the IMU's turn, the steering correction, staleness.
#include <gtest/gtest.h>

#include <stdexcept>

#include "estimation/angles.hpp"
#include "estimation/heading/heading_params.hpp"
#include "estimation/heading/paper_heading_fusion.hpp"

namespace fsae::estimation {
namespace {

constexpr std::int64_t kMs = 1'000'000;
double deg(double d) {
  return d * kDegToRad;
}

TEST(WeightTable, InterpolatesBetweenKnotsAndHoldsTheEnds) {
  const WeightTable t = WeightTable::parse("0.25:0, 2:0.5, 5 : 0.9", "k");
  EXPECT_EQ(t.size(), 3U);
  EXPECT_DOUBLE_EQ(t.at(0), 0);
  EXPECT_DOUBLE_EQ(t.at(0.25), 0);
  EXPECT_DOUBLE_EQ(t.at(1.125), 0.25);  // halfway from 0.25 to 2
  EXPECT_DOUBLE_EQ(t.at(3.5), 0.7);
  EXPECT_DOUBLE_EQ(t.at(50), 0.9);
}

TEST(WeightTable, BadTablesAreRejectedNamingTheKeyAndKnot) {
  for (const char* bad :
       {"", "1", "1:2", "1:-0.1", "2:0.1, 1:0.2", "a:0.5", "1:0.5,,2:0.6", "-1:0", "1:0.5 x"}) {
    EXPECT_THROW((void)WeightTable::parse(bad, "estimation.heading.gps_weight_table"),
                 std::invalid_argument)
        << bad;
  }
  try {
    (void)WeightTable::parse("0:0, 3:0.5, 2:0.6", "estimation.heading.gps_weight_table");
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "estimation.heading.gps_weight_table: knot \" 2:0.6\": speeds must increase from "
              "knot to knot");
  }
}

TEST(HeadingParams, DefaultsParseAndFollowElmenreichsFormula) {
  const HeadingConfig c = make_heading_config(heading_section().defaults());
  // w_G = 1/(1 + (σG/σI)^2) with σI = 2.6 deg and σG = 7.5 deg at 1 m/s, falling as 1/v.
  for (const double v : {1.0, 2.0, 5.0, 10.0}) {
    const double sg = 7.5 / v;
    EXPECT_NEAR(c.gps_weight.at(v), 1.0 / (1.0 + (sg / 2.6) * (sg / 2.6)), 0.01) << v;
  }
  HeadingParams p = heading_section().defaults();
  p.antenna_from_rear_axle_m = 2.0;
  EXPECT_THROW((void)make_heading_config(p), std::invalid_argument);
}

HeadingConfig test_config() {
  HeadingConfig c{WeightTable::parse("0.25:0, 2:0.5, 5:0.9", "t")};
  c.gps_min_speed_mps = 0.25;
  c.imu_heading_sigma_rad = deg(2.6);
  c.wheelbase_m = 1.6;
  c.antenna_from_rear_axle_m = 0.8;
  c.stale_after_ns = 100 * kMs;
  return c;
}

TEST(PaperHeadingFusion, NoGpsWeightBelowTheMinimumSpeedOrWithoutCourse) {
  PaperHeadingFusion f(test_config());
  (void)f.on_imu_heading(0, deg(90));
  HeadingEstimate e = f.on_gps({1, deg(120), 0.2, 0});
  EXPECT_DOUBLE_EQ(e.gps_weight, 0);
  EXPECT_NEAR(e.heading_rad, deg(90), 1e-12);
  e = f.on_gps({2, std::nullopt, 3.0, 0});
  EXPECT_DOUBLE_EQ(e.gps_weight, 0) << "an empty NMEA course carries no heading";
  EXPECT_NEAR(e.sigma_rad, deg(2.6), 1e-12);
}

TEST(PaperHeadingFusion, BlendsOnTheCircleAcrossNorth) {
  PaperHeadingFusion f(test_config());
  (void)f.on_imu_heading(0, deg(358));
  // At 2 m/s the weight is 0.5: halfway between 358 and 6 degrees is 2, not 182.
  const HeadingEstimate e = f.on_gps({1, deg(6), 2.0, 0});
  EXPECT_DOUBLE_EQ(e.gps_weight, 0.5);
  EXPECT_NEAR(e.heading_rad, deg(2), 1e-9);
  // σ_Z² = σI² (1 − w) (paper eq. 2).
  EXPECT_NEAR(e.sigma_rad, deg(2.6) * std::sqrt(0.5), 1e-12);
}

TEST(PaperHeadingFusion, FollowsTheImuTurnBetweenFixes) {
  PaperHeadingFusion f(test_config());
  (void)f.on_imu_heading(0, deg(10));
  (void)f.on_gps({1, deg(20), 5.0, 0});                           // w 0.9: fused 19
  const HeadingEstimate e = f.on_imu_heading(50 * kMs, deg(13));  // the IMU turned +3
  EXPECT_NEAR(e.heading_rad, deg(22), 1e-9);
  EXPECT_FALSE(e.stale);
  EXPECT_TRUE(f.estimate(50 * kMs + 101 * kMs).stale) << "no IMU for longer than stale_after";
  EXPECT_FALSE(f.estimate(50 * kMs + 100 * kMs).stale) << "exactly at the limit is not stale";
}

TEST(PaperHeadingFusion, CourseIsCorrectedForTheAntennasSlipInTurns) {
  PaperHeadingFusion f(test_config());
  // Steering 10 deg right: the antenna 0.8 m ahead of the rear axle on a 1.6 m wheelbase moves
  // at atan(0.5 tan 10 deg) = 5.038 deg right of the heading.
  const double slip = std::atan(0.5 * std::tan(deg(10)));
  EXPECT_NEAR(slip, deg(5.0384), deg(0.0005));
  EXPECT_NEAR(f.heading_from_course(deg(100), deg(10)), deg(100) - slip, 1e-12);
  EXPECT_NEAR(f.heading_from_course(deg(2), deg(10)), wrap_two_pi(deg(2) - slip), 1e-12);
}

TEST(PaperHeadingFusion, GpsAloneBeforeTheImuThenAnchoredAtItsFirstSample) {
  PaperHeadingFusion f(test_config());
  EXPECT_TRUE(f.estimate(0).stale);
  (void)f.on_gps({0, deg(45), 5.0, 0});
  EXPECT_NEAR(f.estimate(1).heading_rad, deg(45), 1e-12);
  (void)f.on_imu_heading(10 * kMs, deg(200));  // the IMU's first word: anchor, not a jump
  EXPECT_NEAR(f.estimate(10 * kMs).heading_rad, deg(45), 1e-12);
  (void)f.on_imu_heading(20 * kMs, deg(205));
  EXPECT_NEAR(f.estimate(20 * kMs).heading_rad, deg(50), 1e-9);
}

}  // namespace
}  // namespace fsae::estimation
