#include "control/map/recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fsae::control::map {
namespace {

constexpr Datum kStart{-31.980569, 115.817807, 0.0};

// Positions along a path given in ENU metres at the start, converted to lat/lon for the recorder.
GeoPoint at(double east_m, double north_m) {
  return LocalFrame(kStart).to_geo({east_m, north_m});
}

TEST(ControlRecorder, WaypointEveryFivePointFiveMetresOfDrivenPath) {
  MapRecorder r({5.5, 30.0});
  ASSERT_TRUE(r.start({kStart.lat_deg, kStart.lon_deg}).ok());
  EXPECT_DOUBLE_EQ(r.map().datum.lat_deg, kStart.lat_deg);
  // 100 m north in 0.1 m steps (10 Hz at 1 m/s).
  for (int i = 1; i <= 1000; ++i) ASSERT_TRUE(r.update(at(0.0, i * 0.1)).ok());
  // 1 at the start + one per 5.5 m: floor(100 / 5.5) = 18.
  ASSERT_EQ(r.map().waypoint_count, 19U);
  EXPECT_NEAR(r.map().waypoints[0].pos.north_m, 0.0, 1e-9);
  for (std::size_t i = 1; i < 19; ++i) {
    const double gap = r.map().waypoints[i].pos.north_m - r.map().waypoints[i - 1].pos.north_m;
    EXPECT_NEAR(gap, 5.5, 0.1 + 1e-6) << i;
  }
}

// Driving north: the lidar sees the edges `ahead_m` in front of the car; each waypoint gets the
// sighting nearest it (within half the 5.5 m spacing), not what was seen beside the car.
TEST(ControlRecorder, RoadEdgesSeenAheadGoOnTheWaypointsWhereTheyLie) {
  MapRecorder r({5.5, 30.0});
  ASSERT_TRUE(r.start({kStart.lat_deg, kStart.lon_deg}).ok());
  // Seen before the car moves: the road 18 m ahead is 2.5 m to the left and 3.0 m to the right.
  r.see_road_edge_rt(EdgeSide::left, at(0.0, 0.0), 0.0, 18.0, 2.5);
  r.see_road_edge_rt(EdgeSide::right, at(0.0, 0.0), 0.0, 18.0, 3.0);
  for (int i = 1; i <= 250; ++i) {
    const double north_m = i * 0.1;
    ASSERT_TRUE(r.update(at(0.0, north_m)).ok());
    // From 5 m on the road narrows: 1.5 m each side from 23 m north. Not seen (negative),
    // beyond the 50 m a map holds and non-finite distances are not kept.
    if (north_m >= 5.0) {
      r.see_road_edge_rt(EdgeSide::left, at(0.0, north_m), 0.0, 18.0, 1.5);
      r.see_road_edge_rt(EdgeSide::right, at(0.0, north_m), 0.0, 18.0, 1.5);
      r.see_road_edge_rt(EdgeSide::right, at(0.0, north_m), 0.0, 18.0, -1.0);
      r.see_road_edge_rt(EdgeSide::left, at(0.0, north_m), 0.0, 18.0, 50.01);
      r.see_road_edge_rt(EdgeSide::left, at(0.0, north_m), 0.0, 18.0, NAN);
    }
  }
  const Map& m = r.map();
  ASSERT_EQ(m.waypoint_count, 5U);  // 0, 5.5, 11, 16.5, 22 m
  // The start and the first 11 m: nothing seen there (the lidar's view began 18 m ahead).
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.waypoints[i].left_edge_m, 0.0) << i;
    EXPECT_EQ(m.waypoints[i].right_edge_m, 0.0) << i;
  }
  EXPECT_DOUBLE_EQ(m.waypoints[3].left_edge_m, 2.5);  // 16.5 m: seen from the start, 18 m on
  EXPECT_DOUBLE_EQ(m.waypoints[3].right_edge_m, 3.0);
  EXPECT_DOUBLE_EQ(m.waypoints[4].left_edge_m, 1.5);  // 22 m: seen from 4 m before it
  EXPECT_DOUBLE_EQ(m.waypoints[4].right_edge_m, 1.5);
}

// A lap: the start's waypoints were behind the lidar's view when they were recorded; the lidar
// saw them across the start as the lap ended, and stop() gives them those sightings.
TEST(ControlRecorder, TheStartOfALapTakesTheEdgesSeenAcrossItAtTheEnd) {
  MapRecorder r({5.5, 30.0});
  ASSERT_TRUE(r.start({kStart.lat_deg, kStart.lon_deg}).ok());
  // A 20 m radius circle anticlockwise from (0, 0) (centre (-20, 0)), the edges seen 15 m
  // along the chord ahead: 2 m left, 2.5 m right.
  const double radius_m = 20.0;
  for (int i = 1; i <= 360; ++i) {
    const double a = i * M_PI / 180.0;
    const GeoPoint here = at(-radius_m + radius_m * std::cos(a), radius_m * std::sin(a));
    ASSERT_TRUE(r.update(here).ok());
    const double heading_rad = std::fmod(2.0 * M_PI - a, 2.0 * M_PI);  // compass, turning left
    const double turn = 15.0 / (2.0 * radius_m);                       // half the chord's angle
    r.see_road_edge_rt(EdgeSide::left, here, heading_rad - turn, 15.0, 2.0);
    r.see_road_edge_rt(EdgeSide::right, here, heading_rad - turn, 15.0, 2.5);
  }
  EXPECT_EQ(r.map().waypoints[0].left_edge_m, 0.0) << "not given before the lap ends";
  r.stop();
  const Map& m = r.map();
  ASSERT_GE(m.waypoint_count, 22U);
  for (std::size_t i = 0; i < m.waypoint_count; ++i) {
    EXPECT_DOUBLE_EQ(m.waypoints[i].left_edge_m, 2.0) << i;
    EXPECT_DOUBLE_EQ(m.waypoints[i].right_edge_m, 2.5) << i;
  }
}

TEST(ControlRecorder, SpacingIsDrivenDistanceNotStraightLine) {
  MapRecorder r({5.5, 30.0});
  ASSERT_TRUE(r.start({kStart.lat_deg, kStart.lon_deg}).ok());
  // A 2 m radius circle: the car never gets more than 4 m from the start, but drives 12.6 m per
  // lap, so it records two waypoints a lap (the original's straight-line rule would record none).
  for (int i = 1; i <= 360; ++i) {
    const double a = i * M_PI / 180.0;
    ASSERT_TRUE(r.update(at(2.0 - 2.0 * std::cos(a), 2.0 * std::sin(a))).ok());
  }
  EXPECT_EQ(r.map().waypoint_count, 3U);
}

TEST(ControlRecorder, FencePostsAtTheCurrentPositionAndErrors) {
  MapRecorder r({5.5, 30.0});
  EXPECT_EQ(r.update(at(1, 1)).error, "not recording");
  EXPECT_EQ(r.add_fence_post(at(1, 1)).error, "not recording");
  EXPECT_FALSE(r.start({91.0, 0.0}).ok());
  ASSERT_TRUE(r.start({kStart.lat_deg, kStart.lon_deg}).ok());
  ASSERT_TRUE(r.add_fence_post(at(3.0, 4.0)).ok());
  EXPECT_NEAR(r.map().fence_posts[0].east_m, 3.0, 1e-6);
  EXPECT_NEAR(r.map().fence_posts[0].north_m, 4.0, 1e-6);
  // A 40 m jump (limit 30 m) is a glitch: rejected, counted, the path length not changed.
  const Status s = r.update(at(0.0, 40.0));
  EXPECT_NE(s.error.find("jumped"), std::string::npos) << s.error;
  EXPECT_EQ(r.rejected_jumps(), 1U);
  EXPECT_TRUE(r.update(at(0.0, 29.0)).ok()) << "29 m is under the limit";
  EXPECT_FALSE(r.update({NAN, 0.0}).ok());
  r.stop();
  EXPECT_FALSE(r.recording());
  EXPECT_EQ(r.map().waypoint_count, 2U);
}

TEST(ControlRecorder, FullMapSaysSo) {
  MapRecorder r({0.5, 30.0});
  ASSERT_TRUE(r.start({kStart.lat_deg, kStart.lon_deg}).ok());
  Status last;
  for (int i = 1; i <= 4200 && last.ok(); ++i) last = r.update(at(0.0, i * 0.6));
  EXPECT_NE(last.error.find("too many waypoints"), std::string::npos) << last.error;
  EXPECT_EQ(r.map().waypoint_count, kMaxWaypoints);
}

}  // namespace
}  // namespace fsae::control::map
