#include "control/map/map_edit.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "tests/control/map_test_util.hpp"

namespace fsae::control::map {
namespace {

GeoPoint geo_of(const Map& m, EnuPoint p) {
  return LocalFrame(m.datum).to_geo(p);
}

// An edit that fails must leave every byte of the map as it was.
void expect_rejected(Map& m, const MapEdit& e, const char* what) {
  auto before = std::make_unique<Map>(m);
  const Status s = apply_edit(m, e);
  EXPECT_NE(s.error.find(what), std::string::npos) << "got: " << s.error;
  EXPECT_EQ(std::memcmp(before.get(), &m, sizeof(Map)), 0) << what;
}

TEST(ControlMapEdit, InsertMoveDeleteWaypoints) {
  auto m = test::line_map(3);  // east 0, 5.5, 11
  ASSERT_TRUE(apply_edit(*m, edit::InsertWaypoint{1, geo_of(*m, {2.0, 7.0}), 3.0}).ok());
  ASSERT_EQ(m->waypoint_count, 4U);
  EXPECT_NEAR(m->waypoints[1].pos.east_m, 2.0, 1e-6);
  EXPECT_NEAR(m->waypoints[1].pos.north_m, 7.0, 1e-6);
  EXPECT_DOUBLE_EQ(m->waypoints[1].speed_limit_mps, 3.0);
  EXPECT_NEAR(m->waypoints[2].pos.east_m, 5.5, 1e-9);
  ASSERT_TRUE(apply_edit(*m, edit::InsertWaypoint{4, geo_of(*m, {20.0, 0.0}), 0.0}).ok());
  EXPECT_NEAR(m->waypoints[4].pos.east_m, 20.0, 1e-6) << "index == count appends";

  ASSERT_TRUE(apply_edit(*m, edit::MoveWaypoint{0, geo_of(*m, {-1.0, -1.0})}).ok());
  EXPECT_NEAR(m->waypoints[0].pos.north_m, -1.0, 1e-6);
  ASSERT_TRUE(apply_edit(*m, edit::DeleteWaypoint{1}).ok());
  ASSERT_EQ(m->waypoint_count, 4U);
  EXPECT_NEAR(m->waypoints[1].pos.east_m, 5.5, 1e-9);
  ASSERT_TRUE(apply_edit(*m, edit::SetSpeedLimit{1, 6.0}).ok());
  EXPECT_DOUBLE_EQ(m->waypoints[1].speed_limit_mps, 6.0);
  ASSERT_TRUE(apply_edit(*m, edit::SetClosed{true}).ok());
  EXPECT_TRUE(m->closed);
}

TEST(ControlMapEdit, FencePosts) {
  auto m = test::line_map(3);
  ASSERT_TRUE(apply_edit(*m, edit::InsertFencePost{geo_of(*m, {1.0, 2.0})}).ok());
  ASSERT_EQ(m->fence_count, 3U);
  ASSERT_TRUE(apply_edit(*m, edit::MoveFencePost{2, geo_of(*m, {4.0, 5.0})}).ok());
  EXPECT_NEAR(m->fence_posts[2].east_m, 4.0, 1e-6);
  ASSERT_TRUE(apply_edit(*m, edit::DeleteFencePost{0}).ok());
  ASSERT_EQ(m->fence_count, 2U);
  EXPECT_NEAR(m->fence_posts[0].east_m, -3.0, 1e-9);
}

TEST(ControlMapEdit, InvalidCommandsChangeNothingAndSayWhy) {
  auto m = test::line_map(3);
  const GeoPoint ok = geo_of(*m, {1.0, 1.0});
  expect_rejected(*m, edit::InsertWaypoint{4, ok, 0.0}, "waypoint insert index 4 is out of range");
  expect_rejected(*m, edit::InsertWaypoint{0, ok, 31.0}, "speed limit");
  expect_rejected(*m, edit::InsertWaypoint{0, {95.0, 0.0}, 0.0}, "not a valid latitude");
  expect_rejected(*m, edit::InsertWaypoint{0, geo_of(*m, {20'500.0, 0.0}), 0.0}, "from the datum");
  expect_rejected(*m, edit::MoveWaypoint{3, ok},
                  "waypoint index 3 is out of range (the map has 3)");
  expect_rejected(*m, edit::DeleteWaypoint{99}, "out of range");
  expect_rejected(*m, edit::SetSpeedLimit{0, -2.0}, "speed limit");
  expect_rejected(*m, edit::MoveFencePost{2, ok}, "fence post index 2");
  expect_rejected(*m, edit::DeleteFencePost{5}, "fence post index 5");
  expect_rejected(*m, edit::InsertFencePost{{0.0, 200.0}}, "not a valid latitude");
  expect_rejected(*m, edit::SetDatum{{0.0, 0.0, 0.0}}, "from the new datum");
  expect_rejected(*m, edit::SetDatum{{NAN, 0.0, 0.0}}, "datum");

  auto empty = std::make_unique<Map>();
  expect_rejected(*empty, edit::InsertFencePost{{1.0, 1.0}}, "no datum");
  auto full = test::line_map(0);
  for (std::size_t i = 0; i < kMaxWaypoints; ++i) full->waypoints[i] = {{1.0, 1.0}, 0.0};
  full->waypoint_count = kMaxWaypoints;
  expect_rejected(*full, edit::InsertWaypoint{0, ok, 0.0}, "too many waypoints (at most 4096)");
}

TEST(ControlMapEdit, SetDatumKeepsEveryPointOnTheGround) {
  auto m = test::line_map(4);
  const GeoPoint wp3 = geo_of(*m, m->waypoints[3].pos);
  const GeoPoint f0 = geo_of(*m, m->fence_posts[0]);
  const Datum moved{m->datum.lat_deg + 0.001, m->datum.lon_deg - 0.002, 10.0};
  ASSERT_TRUE(apply_edit(*m, edit::SetDatum{moved}).ok());
  EXPECT_DOUBLE_EQ(m->datum.lat_deg, moved.lat_deg);
  const GeoPoint wp3_after = geo_of(*m, m->waypoints[3].pos);
  const GeoPoint f0_after = geo_of(*m, m->fence_posts[0]);
  // 1e-9 deg is 0.1 mm.
  EXPECT_NEAR(wp3_after.lat_deg, wp3.lat_deg, 1e-9);
  EXPECT_NEAR(wp3_after.lon_deg, wp3.lon_deg, 1e-9);
  EXPECT_NEAR(f0_after.lat_deg, f0.lat_deg, 1e-9);
  // ~111 m further south of the new datum than before.
  EXPECT_NEAR(m->waypoints[3].pos.north_m, 1.0 - 110.9, 0.5);
}

}  // namespace
}  // namespace fsae::control::map
