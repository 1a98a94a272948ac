// Scenario files: the shipped ones load, bad ones fail naming file, line and key; the track
// geometry gives the offsets and heights the scenario describes.
#include "sim/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace fsae::sim {
namespace {

constexpr const char* kMinimal = R"(name = "t"
[datum]
lat_deg = -31.98
lon_deg = 115.81
[start]
heading_deg = 90
[track]
width_m = 8
verge = "curb"
cross_fall_pct = 2.0
[[track.point]]
east_m = 0
north_m = 0
[[track.point]]
east_m = 100
north_m = 0
)";

// Expects parse_scenario(text) to fail at `line` naming `key`.
void expect_error(const std::string& text, int line, const std::string& key,
                  const std::string& fragment) {
  try {
    (void)parse_scenario(text, "bad.toml");
    FAIL() << "no error for " << key;
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.source, "bad.toml");
    EXPECT_EQ(e.line_number, line) << e.what();
    EXPECT_EQ(e.dotted_key, key) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Scenario, ShippedScenariosLoad) {
  for (const char* name : {"paper-loop", "grass-road", "curb-road", "autocross"}) {
    const auto s = load_scenario(std::string("config/scenarios/") + name + ".toml");
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.track.empty());
    EXPECT_NEAR(s.datum_lat_deg, -31.980569, 1e-9);
    // The start pose is on the road.
    const auto w = s.track.locate(s.start_east_m, s.start_north_m);
    EXPECT_LT(std::abs(w.offset_m), w.half_width_m) << name;
  }
}

TEST(Scenario, PaperLoopIsTwoNorthSouthStraights) {
  const auto s = load_scenario("config/scenarios/paper-loop.toml");
  EXPECT_TRUE(s.track.closed());
  // 2 x 60 m straights plus two 10 m radius semicircles (a 12-sided polygon is 1 % shorter).
  EXPECT_NEAR(s.track.length_m(), 120 + 2 * M_PI * 10, 0.02 * (120 + 2 * M_PI * 10));
  double e = 0, n = 0, h = 0;
  s.track.pose_at(10, e, n, h);
  EXPECT_NEAR(h, M_PI / 2, 1e-9);  // heading north on the west straight
  s.track.pose_at(60 + M_PI * 10 + 10, e, n, h);
  EXPECT_NEAR(std::abs(h), M_PI / 2, 0.3);  // south on the east straight
  EXPECT_NEAR(e, 20, 0.5);
  EXPECT_EQ(s.gps.fix_quality, 1);
  EXPECT_NEAR(s.start_yaw_rad, M_PI / 2, 1e-12);
}

TEST(Scenario, AutocrossUsesRtkAndHasCones) {
  const auto s = load_scenario("config/scenarios/autocross.toml");
  EXPECT_EQ(s.gps.fix_quality, 4);
  EXPECT_GT(s.obstacles.size(), 10u);
  EXPECT_GT(s.track.length_m(), 300);
}

// [track.cones]: a line along each edge, every cone beyond its edge by outside_m, one per
// spacing of centre line, none on the road, none bunched up inside a corner.
TEST(Scenario, ConeLinesMarkBothEdgesFromTheTrack) {
  const auto s = parse_scenario(std::string(kMinimal) + "[track.cones]\nspacing_m = 5\n", "c.toml");
  // 100 m open: stations 0, 5, ... 100 on each side.
  ASSERT_EQ(s.obstacles.size(), 42u);
  int left = 0;
  for (const Obstacle& o : s.obstacles) {
    EXPECT_NEAR(std::fabs(o.north_m), 4.0 + 0.3, 1e-9);  // the 8 m road's edge, plus 0.3
    EXPECT_NEAR(std::fmod(o.east_m, 5.0), 0.0, 1e-9);
    EXPECT_EQ(o.classification, 1);
    left += o.north_m > 0 ? 1 : 0;
  }
  EXPECT_EQ(left, 21);
  const auto a = load_scenario("config/scenarios/autocross.toml");
  std::printf("autocross: %zu cones\n", a.obstacles.size());
  // About 408 m of centre line each side, less what the corners' insides leave out.
  EXPECT_GT(a.obstacles.size(), 140u);
  EXPECT_LE(a.obstacles.size(), 164u);
  for (const Obstacle& o : a.obstacles) {
    const TrackWhere w = a.track.locate(o.east_m, o.north_m);
    EXPECT_GT(std::fabs(w.offset_m), w.half_width_m + 0.15) << o.east_m << ", " << o.north_m;
    for (const Obstacle& p : a.obstacles) {
      if (&p == &o) continue;
      EXPECT_GE(std::hypot(p.east_m - o.east_m, p.north_m - o.north_m), 2.5);
    }
  }
}

TEST(Scenario, TrackOffsetsAndHeights) {
  const auto s = parse_scenario(kMinimal, "min.toml");
  const auto& t = s.track;
  auto w = t.locate(50, 2);
  EXPECT_NEAR(w.offset_m, 2.0, 1e-12);  // north of an eastbound road = left
  EXPECT_NEAR(w.station_m, 50, 1e-12);
  SurfaceKind k{};
  EXPECT_NEAR(t.height_m(w, 50, 2, &k), -0.04, 1e-12);  // 2 % crown over 2 m
  EXPECT_EQ(k, SurfaceKind::road);
  w = t.locate(50, -4.5);
  EXPECT_NEAR(t.height_m(w, 50, -4.5, &k), -0.08 + 0.12, 1e-12);  // kerb step at the edge
  EXPECT_EQ(k, SurfaceKind::curb);
}

TEST(Scenario, GrassIsRoughButFixed) {
  std::vector<TrackPoint> pts{{0, 0, 3, 3, Verge::grass}, {100, 0, 3, 3, Verge::grass}};
  TrackSurface surf;
  surf.grass_roughness_m = 0.05;
  const Track t(pts, false, surf);
  double lo = 1, hi = -1;
  for (int i = 0; i < 1000; ++i) {
    const double e = i * 0.093, n = 4 + (i % 7) * 0.21;
    const auto w = t.locate(e, n);
    const double z = t.height_m(w, e, n);
    EXPECT_EQ(z, t.height_m(w, e, n));  // the same surface every time it is asked
    lo = std::min(lo, z + 0.06);
    hi = std::max(hi, z + 0.06);
  }
  EXPECT_GE(lo, -0.05 - 1e-9);
  EXPECT_LE(hi, 0.05 + 1e-9);
  EXPECT_GT(hi - lo, 0.04);  // actually rough
}

TEST(Scenario, ErrorsNameFileLineAndKey) {
  std::string text = kMinimal;
  expect_error(text + "[gps]\nbias_sigma_m = 500\n", 18, "gps.bias_sigma_m", "out of range");
  expect_error(text + "[gps]\nprofile = \"survey\"\n", 18, "gps.profile", "consumer");
  expect_error(text + "[imu]\nmodel = \"mk9\"\n", 18, "imu.model", "not one of");
  expect_error(text + "[lidar]\nportt = 1\n", 18, "lidar.portt", "unknown key");
  expect_error(text + "colour = 3\n", 17, "track.point[1].colour", "unknown key");
  expect_error(text + "[vehicle.dynamics]\nmass_kg = \"heavy\"\n", 18, "vehicle.dynamics.mass_kg",
               "number");
  expect_error(text + "[vehicle]\nmass_kg = 300\n", 18, "vehicle.mass_kg", "unknown key");
  std::string bad_verge = kMinimal;
  bad_verge.replace(bad_verge.find("\"curb\""), 6, "\"sand\"");
  expect_error(bad_verge, 9, "track.verge", "grass");
  std::string no_lat = kMinimal;
  no_lat.replace(no_lat.find("lat_deg = -31.98\n"), 17, "");
  expect_error(no_lat, 2, "datum.lat_deg", "missing");
  expect_error("name = \"x\"\n[datum\n", 2, "", "");
  expect_error(text + "[track.cones]\nspacing_m = 0\n", 18, "track.cones.spacing_m",
               "out of range");
  expect_error(text + "[track.cones]\noutside_m = 1\n", 17, "track.cones.spacing_m", "missing");
  expect_error(text + "[track.cones]\nspacing_m = 5\ncolour = 2\n", 19, "track.cones.colour",
               "unknown key");
  std::string repeat = kMinimal;
  repeat.replace(repeat.find("east_m = 100"), 12, "east_m = 0");
  expect_error(repeat, 11, "track.point", "repeats");
}

TEST(Scenario, MissingFileIsAnError) {
  EXPECT_THROW((void)load_scenario("config/scenarios/no-such.toml"), ScenarioError);
}

TEST(Scenario, CompassAndEnuYaw) {
  EXPECT_NEAR(yaw_from_compass_deg(0), M_PI / 2, 1e-12);
  EXPECT_NEAR(yaw_from_compass_deg(90), 0, 1e-12);
  EXPECT_NEAR(compass_deg_from_yaw(M_PI), 270, 1e-9);
}

}  // namespace
}  // namespace fsae::sim
