#include "control/trajectory/spline.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fsae::control::trajectory {
namespace {

using map::EnuPoint;

TEST(ControlSpline, PassesThroughEveryKnotAtItsPseudoTime) {
  const EnuPoint k[] = {{0, 0}, {5, 1}, {9, 6}, {10, 12}};
  PseudoTimeSpline s;
  s.fit(k, 4, 2.0);
  ASSERT_TRUE(s.valid());
  double t = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (i > 0)
      t += std::hypot(k[i].east_m - k[i - 1].east_m, k[i].north_m - k[i - 1].north_m) / 2.0;
    const EnuPoint p = s.position(t);
    EXPECT_NEAR(p.east_m, k[i].east_m, 1e-9) << i;
    EXPECT_NEAR(p.north_m, k[i].north_m, 1e-9) << i;
  }
  EXPECT_NEAR(s.end_time_s(), t, 1e-12);
  // Natural ends: no second derivative at either end.
  EXPECT_NEAR(s.acceleration(0.0).east_m, 0.0, 1e-12);
  EXPECT_NEAR(s.acceleration(t).north_m, 0.0, 1e-12);
}

TEST(ControlSpline, StraightKnotsGiveAStraightConstantSpeedPath) {
  const EnuPoint k[] = {{0, 0}, {3, 4}, {6, 8}, {9, 12}};
  PseudoTimeSpline s;
  s.fit(k, 4, 1.0);
  for (double t = 0.0; t <= 15.0; t += 0.5) {
    const EnuPoint v = s.velocity(t);
    EXPECT_NEAR(v.east_m, 0.6, 1e-9);
    EXPECT_NEAR(v.north_m, 0.8, 1e-9);
    EXPECT_NEAR(s.curvature_1pm(t), 0.0, 1e-9);
  }
}

TEST(ControlSpline, CurvatureOfACircleAndItsSign) {
  // Knots on a 20 m circle, going clockwise (a right turn) from north.
  EnuPoint k[7];
  for (int i = 0; i < 7; ++i) {
    const double a = i * 0.25;
    k[i] = {20.0 - 20.0 * std::cos(a), 20.0 * std::sin(a)};
  }
  PseudoTimeSpline s;
  s.fit(k, 7, 1.0);
  // Mid-span, away from the natural ends, the curvature is close to 1/20.
  EXPECT_NEAR(s.curvature_1pm(s.end_time_s() / 2.0), 0.05, 0.002);
  for (auto& p : k) p.east_m = -p.east_m;  // mirrored: a left turn
  s.fit(k, 7, 1.0);
  EXPECT_NEAR(s.curvature_1pm(s.end_time_s() / 2.0), -0.05, 0.002);
}

TEST(ControlSpline, CoincidentKnotsAreSkippedAndOneKnotIsInvalid) {
  const EnuPoint k[] = {{0, 0}, {0, 0}, {0, 5}};
  PseudoTimeSpline s;
  s.fit(k, 3, 1.0);
  ASSERT_TRUE(s.valid());
  EXPECT_NEAR(s.end_time_s(), 5.0, 1e-12);
  s.fit(k, 2, 1.0);
  EXPECT_FALSE(s.valid());
}

}  // namespace
}  // namespace fsae::control::trajectory
