// Road edges and the racing line in map files (issue 17 item 2): `.wyp` version 3 and GeoJSON
// carry them; versions 1 and 2 still load; bad edges are refused with the place and the reason.

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "control/map/geojson.hpp"
#include "control/map/wyp_format.hpp"
#include "tests/control/map_test_util.hpp"

namespace fsae::control::map {
namespace {

// A straight map with edges on every waypoint and a three-point racing line.
std::unique_ptr<Map> edged_map() {
  auto m = test::line_map(5);
  for (std::size_t i = 0; i < m->waypoint_count; ++i) {
    EXPECT_TRUE(set_waypoint_edges(*m, i, 2.0 + 0.25 * static_cast<double>(i), 3.5).ok());
  }
  for (const double e : {0.0, 10.0, 20.0}) {
    EXPECT_TRUE(append_point(*m, PointKind::racing_line_point, {e, 1.5 - 0.1 * e}).ok());
  }
  return m;
}

void expect_same_edges_and_line(const Map& a, const Map& b) {
  ASSERT_EQ(a.waypoint_count, b.waypoint_count);
  for (std::size_t i = 0; i < a.waypoint_count; ++i) {
    EXPECT_DOUBLE_EQ(a.waypoints[i].left_edge_m, b.waypoints[i].left_edge_m) << i;
    EXPECT_DOUBLE_EQ(a.waypoints[i].right_edge_m, b.waypoints[i].right_edge_m) << i;
    EXPECT_DOUBLE_EQ(a.waypoints[i].speed_limit_mps, b.waypoints[i].speed_limit_mps) << i;
  }
  ASSERT_EQ(a.racing_line_count, b.racing_line_count);
  for (std::size_t i = 0; i < a.racing_line_count; ++i) {
    EXPECT_NEAR(a.racing_line_points[i].east_m, b.racing_line_points[i].east_m, 1e-6) << i;
    EXPECT_NEAR(a.racing_line_points[i].north_m, b.racing_line_points[i].north_m, 1e-6) << i;
  }
}

TEST(ControlMapEdges, Version3RoundTripKeepsEdgesAndLine) {
  const auto m = edged_map();
  std::string text;
  // Asked for version 2, a map with edges is written as version 3, the lowest that holds them.
  ASSERT_TRUE(format_wyp(*m, WypVersion::v2, text).ok());
  EXPECT_NE(text.find("\nV,3\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nR2,"), std::string::npos) << text;
  auto back = std::make_unique<Map>();
  const Status s = parse_wyp(text, "t.wyp", *back);
  ASSERT_TRUE(s.ok()) << s.error;
  expect_same_edges_and_line(*m, *back);
}

TEST(ControlMapEdges, MapsWithoutEdgesStayVersion2AndOldFilesLoad) {
  const auto plain = test::line_map(4);
  std::string text;
  ASSERT_TRUE(format_wyp(*plain, WypVersion::v2, text).ok());
  EXPECT_NE(text.find("\nV,2\n"), std::string::npos) << text;
  auto back = std::make_unique<Map>();
  ASSERT_TRUE(parse_wyp(text, "t.wyp", *back).ok());
  EXPECT_FALSE(back->has_edges());
  EXPECT_EQ(back->racing_line_count, 0U);
  // A version 1 file (no header) still loads, edgeless.
  ASSERT_TRUE(parse_wyp("D,-31.98,115.81\n0,1,2\n1,5,6\n", "old.wyp", *back).ok());
  EXPECT_EQ(back->waypoint_count, 2U);
  EXPECT_FALSE(back->has_edges());
}

TEST(ControlMapEdges, Version1RefusesEdgesAndLine) {
  auto m = edged_map();
  for (std::size_t i = 0; i < m->waypoint_count; ++i) m->waypoints[i].speed_limit_mps = 0.0;
  std::string text;
  EXPECT_NE(format_wyp(*m, WypVersion::v1_legacy, text).error.find("road edges"),
            std::string::npos);
  for (std::size_t i = 0; i < m->waypoint_count; ++i) {
    m->waypoints[i].left_edge_m = m->waypoints[i].right_edge_m = 0.0;
  }
  EXPECT_NE(format_wyp(*m, WypVersion::v1_legacy, text).error.find("racing line"),
            std::string::npos);
}

TEST(ControlMapEdges, BadEdgesAndRecordsNameFileLineAndReason) {
  struct Case {
    const char* text;
    const char* where;
    const char* what;
  };
  // The limit (50 m) written again here, independently of kMaxEdgeDistance_m.
  const Case cases[] = {
      {"V,3\nD,1,2\n0,1,2,0,-0.5,3\n", "t.wyp:3:", "left edge"},
      {"V,3\nD,1,2\n0,1,2,0,3,-1\n", "t.wyp:3:", "right edge"},
      {"V,3\nD,1,2\n0,1,2,0,50.01,3\n", "t.wyp:3:", "outside"},
      {"V,3\nD,1,2\n0,1,2,0,nan,3\n", "t.wyp:3:", "not a finite number"},
      {"V,3\nD,1,2\n0,1,2,0,inf,3\n", "t.wyp:3:", "not a finite number"},
      {"V,3\nD,1,2\n0,1,2,0,3\n", "t.wyp:3:", "3, 4 or 6 fields"},
      {"V,2\nD,1,2\n0,1,2,0,3,3\n", "t.wyp:3:", "need version 3"},
      {"V,2\nD,1,2\nR0,1,2\n", "t.wyp:3:", "needs version 3"},
      {"V,3\nD,1,2\nR0,1,2,3\n", "t.wyp:3:", "needs 3"},
      {"V,3\nD,1,2\nR0,91,2\n", "t.wyp:3:", "out of range"},
  };
  for (const auto& c : cases) {
    auto m = std::make_unique<Map>();
    const Status s = parse_wyp(c.text, "t.wyp", *m);
    ASSERT_FALSE(s.ok()) << c.text;
    EXPECT_EQ(s.error.rfind(c.where, 0), 0U) << c.text << " -> " << s.error;
    EXPECT_NE(s.error.find(c.what), std::string::npos) << c.text << " -> " << s.error;
  }
  auto m = std::make_unique<Map>();
  const Status ok = parse_wyp("V,3\nD,1,2\n0,1,2,0,50,0\n", "t.wyp", *m);
  ASSERT_TRUE(ok.ok()) << ok.error;
  EXPECT_DOUBLE_EQ(m->waypoints[0].left_edge_m, 50.0);
}

TEST(ControlMapEdges, GeoJsonCarriesEdgesAsPropertiesAndTheLine) {
  const auto m = edged_map();
  std::string text;
  ASSERT_TRUE(format_geojson(*m, text).ok());
  const auto doc = nlohmann::json::parse(text);
  EXPECT_DOUBLE_EQ(doc["features"][1]["properties"]["left_edge_m"].get<double>(), 2.0);
  bool has_line = false;
  for (const auto& f : doc["features"]) {
    if (f["properties"]["kind"] == "racing_line") {
      has_line = true;
      EXPECT_EQ(f["geometry"]["coordinates"].size(), 3U);
    }
  }
  EXPECT_TRUE(has_line);
  auto back = std::make_unique<Map>();
  const Status s = parse_geojson(text, "t.geojson", *back);
  ASSERT_TRUE(s.ok()) << s.error;
  expect_same_edges_and_line(*m, *back);

  auto bad = doc;
  bad["features"][2]["properties"]["right_edge_m"] = -2.0;
  const Status e = parse_geojson(bad.dump(), "t.geojson", *back);
  EXPECT_NE(e.error.find("feature 2: waypoint: right edge"), std::string::npos) << e.error;
  bad = doc;
  bad["features"][2]["properties"]["left_edge_m"] = "wide";
  EXPECT_NE(parse_geojson(bad.dump(), "t.geojson", *back).error.find("feature 2: left_edge_m"),
            std::string::npos);
}

}  // namespace
}  // namespace fsae::control::map
