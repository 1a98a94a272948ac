#include "control/trajectory/route_curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace fsae::control::trajectory {
namespace {

using map::EnuPoint;

// Waypoints every 30 degrees on a circle of radius 10 m about the origin, clockwise from north
// (a right-hand lap): the curve through them must lie on the circle, with its curvature and
// tangent, far better than the chords (which sag 10 (1 - cos 15 deg) = 0.34 m inside).
std::unique_ptr<map::Map> circle_lap() {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  m->closed = true;
  for (int k = 0; k < 12; ++k) {
    const double a = k * std::numbers::pi / 6;
    m->waypoints[m->waypoint_count++] = {{10 * std::sin(a), 10 * std::cos(a)}, 0.0};
  }
  return m;
}

TEST(ControlRouteCurve, FollowsACircleThroughItsWaypoints) {
  auto m = circle_lap();
  ProgressState s;
  s.next = 3;  // between the waypoints at 60 and 90 degrees
  for (const double offset_m : {0.0, 0.5, -0.5}) {
    // Midway, where a chord is furthest from the circle; offset outwards (left of a right turn).
    const double a = 75 * std::numbers::pi / 180;
    const double r = 10 + offset_m;
    const RoutePoint p = nearest_on_route(*m, s, {r * std::sin(a), r * std::cos(a)});
    ASSERT_TRUE(p.valid);
    EXPECT_NEAR(p.cross_track_m, offset_m, 0.02) << "chord error would be 0.34 m";
    EXPECT_NEAR(p.heading_rad, a + std::numbers::pi / 2, 0.01);
    EXPECT_NEAR(p.curvature_1pm, 0.1, 0.01);
    EXPECT_NEAR(p.u, 0.5, 0.02);
  }
}

TEST(ControlRouteCurve, HeadingIsContinuousThroughAWaypoint) {
  auto m = circle_lap();
  ProgressState before, after;
  before.next = 3;
  after.next = 4;
  const EnuPoint at_waypoint = m->waypoints[3].pos;
  const RoutePoint a = nearest_on_route(*m, before, at_waypoint);
  const RoutePoint b = nearest_on_route(*m, after, at_waypoint);
  ASSERT_TRUE(a.valid && b.valid);
  EXPECT_NEAR(a.heading_rad, b.heading_rad, 1e-9) << "a straight segment's would jump 30 deg";
  EXPECT_NEAR(a.cross_track_m, 0.0, 1e-9);
}

TEST(ControlRouteCurve, StraightOpenRouteAndItsEnds) {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  for (const EnuPoint p : {EnuPoint{0, 0}, EnuPoint{0, 10}, EnuPoint{0, 20}}) {
    m->waypoints[m->waypoint_count++] = {p, 0.0};
  }
  ProgressState s;
  start_progress(s, {0, -5});
  s.next = 1;
  const RoutePoint p = nearest_on_route(*m, s, {-1.0, 5.0});
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.cross_track_m, 1.0, 1e-9);  // left of a northward route
  EXPECT_NEAR(p.curvature_1pm, 0.0, 1e-12);
  EXPECT_NEAR(p.heading_rad, 0.0, 1e-12);
  // Beyond the next waypoint (progress not yet moved on): the end point, offset square to it.
  const RoutePoint q = nearest_on_route(*m, s, {1.0, 12.0});
  EXPECT_DOUBLE_EQ(q.u, 1.0);
  EXPECT_NEAR(q.cross_track_m, -1.0, 1e-9);
  s.finished = true;
  EXPECT_FALSE(nearest_on_route(*m, s, {0, 5}).valid);
}

}  // namespace
}  // namespace fsae::control::trajectory
