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

TEST(ControlRecorder, RoadEdgesSeenAreStoredOnTheWaypointsRecorded) {
  MapRecorder r({5.5, 30.0});
  r.set_road_edges_rt(2.5, 3.0);
  ASSERT_TRUE(r.start({kStart.lat_deg, kStart.lon_deg}).ok());
  for (int i = 1; i <= 60; ++i) ASSERT_TRUE(r.update(at(0.0, i * 0.1)).ok());  // to 6 m
  // Not seen (negative), then beyond the 50 m a map holds, then non-finite: unknown (0).
  r.set_road_edges_rt(-1.0, 50.01);
  for (int i = 61; i <= 120; ++i) ASSERT_TRUE(r.update(at(0.0, i * 0.1)).ok());  // to 12 m
  r.set_road_edges_rt(NAN, 50.0);
  for (int i = 121; i <= 170; ++i) ASSERT_TRUE(r.update(at(0.0, i * 0.1)).ok());  // to 17 m
  const Map& m = r.map();
  ASSERT_EQ(m.waypoint_count, 4U);
  EXPECT_DOUBLE_EQ(m.waypoints[0].left_edge_m, 2.5);
  EXPECT_DOUBLE_EQ(m.waypoints[1].right_edge_m, 3.0);
  EXPECT_DOUBLE_EQ(m.waypoints[2].left_edge_m, 0.0);
  EXPECT_DOUBLE_EQ(m.waypoints[2].right_edge_m, 0.0);
  EXPECT_DOUBLE_EQ(m.waypoints[3].left_edge_m, 0.0);
  EXPECT_DOUBLE_EQ(m.waypoints[3].right_edge_m, 50.0);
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
