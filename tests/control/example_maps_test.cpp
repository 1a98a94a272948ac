// The example maps in config/maps/ load (tests run from the source root).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "control/map/map_file.hpp"
#include "control/trajectory/speed_profile.hpp"

namespace fsae::control::map {
namespace {

TEST(ControlExampleMaps, LapMapLoadsClosedWithItsSlowSection) {
  auto m = std::make_unique<Map>();
  const Status s = load_map_file_blocking("config/maps/example-loop.wyp", *m);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_TRUE(m->closed);
  EXPECT_EQ(m->waypoint_count, 37U);
  EXPECT_EQ(m->fence_count, 3U);
  EXPECT_DOUBLE_EQ(m->waypoints[7].speed_limit_mps, 4.0);
  // The first straight runs north from the datum, 5.5 m apart.
  EXPECT_NEAR(m->waypoints[1].pos.north_m, 5.5, 0.05);
  EXPECT_NEAR(m->waypoints[1].pos.east_m, 0.0, 1e-6);
  trajectory::SpeedProfile p;
  trajectory::build_speed_profile(*m, {10.0, 4.0, 2.5, 0.8, 1}, p);
  EXPECT_LE(p.speed_mps[7], 4.0);
}

TEST(ControlExampleMaps, LegacyMapImportsNearTheLapMap) {
  auto lap = std::make_unique<Map>();
  auto old = std::make_unique<Map>();
  ASSERT_TRUE(load_map_file_blocking("config/maps/example-loop.wyp", *lap).ok());
  const Status s = load_map_file_blocking("config/maps/example-legacy.wyp", *old);
  ASSERT_TRUE(s.ok()) << s.error;
  ASSERT_EQ(old->waypoint_count, 12U);
  // Both files were written from the same lat/lon; the legacy one through the original
  // projection, which the import inverts exactly (to the 17 digits printed).
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_NEAR(old->waypoints[i].pos.east_m, lap->waypoints[i].pos.east_m, 1e-3) << i;
    EXPECT_NEAR(old->waypoints[i].pos.north_m, lap->waypoints[i].pos.north_m, 1e-3) << i;
  }
}

}  // namespace
}  // namespace fsae::control::map
