// The racing line stored in a map (control/racing/map_line.hpp): inside the edges less half the
// car and the margin, at about the waypoints' spacing; none without edges; refusals naming the
// waypoint and the reason.

#include "control/racing/map_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "tests/racing/racing_fixtures.hpp"

namespace fsae::control::racing {
namespace {

// A closed circle of `n` waypoints, radius r, with the given edges at every waypoint.
std::unique_ptr<msg::Map> circle_map(double r, int n, double left_m, double right_m) {
  auto m = std::make_unique<msg::Map>();
  m->has_datum = true;
  m->closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    m->waypoints[m->waypoint_count++] = {{r * std::cos(a), r * std::sin(a)}, 0.0, left_m, right_m};
  }
  return m;
}

// How far the map's racing line strays outside the annulus inner_m .. outer_m about the origin.
double outside_annulus_m(const msg::Map& m, double inner_m, double outer_m) {
  double outside_m = 0;
  for (const auto& p : m.racing_line()) {
    const double radius = std::hypot(p.east_m, p.north_m);
    outside_m = std::max({outside_m, radius - outer_m, inner_m - radius});
  }
  return outside_m;
}

TEST(RacingMapLine, NoEdgesNoLine) {
  auto m = circle_map(20, 24, 0, 0);
  m->racing_line_count = 5;  // a stale line is dropped
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), test::default_racing());
  EXPECT_TRUE(r.ok()) << r.error;
  EXPECT_FALSE(r.has_line);
  EXPECT_EQ(m->racing_line_count, 0U);
}

TEST(RacingMapLine, InsideTheEdgesAtTheWaypointsSpacing) {
  // r = 20 m, 3 m each side: the car's centre may take radii 18.0 .. 22.0 m (1.4 m car: half
  // 0.7 m, margin 0.3 m, written again here).
  auto m = circle_map(20, 24, 3, 3);
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), test::default_racing());
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_TRUE(r.has_line);
  // 24 waypoints on a 125.7 m lap (5.2 m apart): the line keeps about that spacing.
  EXPECT_GE(m->racing_line_count, 20U);
  EXPECT_LE(m->racing_line_count, 30U);
  // The chords of a resampled circle cut inside by s^2 / 8R (0.17 m at 5.2 m on 20 m).
  EXPECT_LE(outside_annulus_m(*m, 18.0, 22.0), 0.2);
  EXPECT_GE(r.min_clearance_m, 0.3 - 1e-6);
  EXPECT_GT(r.lap_s, 0);
  // The waypoints are a 24-gon, whose corners the line rounds more tightly than the circle
  // (16.6 m seen): never below the car's 3.58 m turning circle.
  EXPECT_GT(r.min_radius_m, 3.58);
}

// The defaults' margins, written here: 0.3 m from an edge, 0.5 m more for tracking.
RacingConfig with_allowance() {
  RacingConfig rc = test::default_racing();
  rc.edge_margin_m = 0.3;
  rc.tracking_allowance_m = 0.5;
  return rc;
}

TEST(RacingMapLine, TheLineKeepsTheTrackingAllowanceWhereTheRoadHasRoomForIt) {
  RacingConfig rc = with_allowance();
  // 3 m each side: room for the whole allowance, so the car's centre stays within radii
  // 18.5 .. 21.5 m (edges less 0.7 + 0.3 + 0.5) and 0.8 m is left between its side and an edge.
  auto m = circle_map(20, 24, 3, 3);
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), rc);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_GE(r.min_clearance_m, 0.8 - 1e-6);
  EXPECT_LE(outside_annulus_m(*m, 18.5, 21.5), 0.2);  // the chords' s^2 / 8R, as above
  // Without it, the same road's line comes 0.3 m from an edge: the allowance is what moved it.
  rc.tracking_allowance_m = 0;
  auto bare = circle_map(20, 24, 3, 3);
  const MapLineResult b = set_racing_line(*bare, test::simulated_car(), rc);
  ASSERT_TRUE(b.ok()) << b.error;
  EXPECT_LT(b.min_clearance_m, 0.5);
}

TEST(RacingMapLine, ANarrowRoadGivesUpTheAllowanceNotTheLine) {
  const RacingConfig rc = with_allowance();
  // 1.2 m each side: 0.2 m beyond the car and its margins on each side, so 0.2 m of the
  // allowance is kept and the road is driven (not refused as narrower than the car).
  auto m = circle_map(20, 24, 1.2, 1.2);
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), rc);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.min_clearance_m, 0.5, 0.05);
}

TEST(RacingMapLine, AMissingEdgeIsNamed) {
  auto m = circle_map(20, 24, 3, 3);
  m->waypoints[7].right_edge_m = 0;
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), test::default_racing());
  EXPECT_NE(r.error.find("waypoint 7"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("no right road edge"), std::string::npos) << r.error;
  EXPECT_TRUE(r.edges_incomplete) << "a centre-line map still (the operator saves it so)";
  EXPECT_EQ(m->racing_line_count, 0U);
}

TEST(RacingMapLine, NarrowerThanTheCarIsRefusedWithThePlace) {
  // 2 m is what the car needs (1.4 + 2 * 0.3): 0.99 m + 0.99 m is just under.
  auto m = circle_map(20, 24, 3, 3);
  m->waypoints[5].left_edge_m = 0.99;
  m->waypoints[5].right_edge_m = 0.99;
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), test::default_racing());
  EXPECT_NE(r.error.find("point 5"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("narrower than the car"), std::string::npos) << r.error;
  EXPECT_FALSE(r.edges_incomplete);
  EXPECT_EQ(m->racing_line_count, 0U);
  // Just over: 1.01 m each side is driven.
  m->waypoints[5].left_edge_m = 1.01;
  m->waypoints[5].right_edge_m = 1.01;
  EXPECT_TRUE(set_racing_line(*m, test::simulated_car(), test::default_racing()).ok());
}

TEST(RacingMapLine, TighterThanTheTurningCircleIsRefusedWithThePlace) {
  // A 2.5 m circle, 1.5 m each side: the widest line is 3.0 m, under the simulated car's
  // 3.58 m turning circle (wheelbase / tan(lock)).
  auto m = circle_map(2.5, 12, 1.5, 1.5);
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), test::default_racing());
  EXPECT_NE(r.error.find("too tight"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("station"), std::string::npos) << r.error;
  EXPECT_EQ(m->racing_line_count, 0U);
  // A tight centre line on a wide road is driven on a wider line instead: 2.5 m, 3 m each side.
  m = circle_map(2.5, 12, 3, 3);
  const MapLineResult wide = set_racing_line(*m, test::simulated_car(), test::default_racing());
  EXPECT_TRUE(wide.ok()) << wide.error;
  EXPECT_GE(wide.min_radius_m, 3.58);
}

TEST(RacingMapLine, OpenMapKeepsBothEndsAndNeedsNoEdgeAtItsLast) {
  auto m = std::make_unique<msg::Map>();
  m->has_datum = true;
  for (int i = 0; i < 20; ++i) {
    const double e = 5.0 * i;
    m->waypoints[m->waypoint_count++] = {{e, 3.0 * std::sin(e / 15.0)}, 0.0, 2.5, 2.5};
  }
  m->waypoints[19].left_edge_m = m->waypoints[19].right_edge_m = 0;
  const MapLineResult r = set_racing_line(*m, test::simulated_car(), test::default_racing());
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_GE(m->racing_line_count, 2U);
  const auto line = m->racing_line();
  EXPECT_NEAR(line.front().east_m, 0.0, 1.6);
  EXPECT_NEAR(line.back().east_m, 95.0, 1.6);
}

}  // namespace
}  // namespace fsae::control::racing
