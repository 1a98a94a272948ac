#include "control/map/geojson.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/control/map_test_util.hpp"

namespace fsae::control::map {
namespace {

TEST(ControlGeoJson, ExportIsAFeatureCollectionThatImportsBack) {
  auto m = test::line_map(6);
  m->closed = true;
  (void)append_point(*m, PointKind::detected_post, {1.0, 2.0});
  std::string text;
  ASSERT_TRUE(format_geojson(*m, text).ok());
  const auto doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc["type"], "FeatureCollection");
  // datum + 6 waypoints + route + 2 fences + 1 detected
  EXPECT_EQ(doc["features"].size(), 11U);
  const auto& first_wp = doc["features"][1];
  EXPECT_EQ(first_wp["properties"]["kind"], "waypoint");
  // [lon, lat] order (RFC 7946 §3.1.1).
  EXPECT_NEAR(first_wp["geometry"]["coordinates"][0].get<double>(), 115.8178, 1e-3);

  auto back = std::make_unique<Map>();
  const Status s = parse_geojson(text, "t.geojson", *back);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_TRUE(back->closed);
  EXPECT_DOUBLE_EQ(back->datum.alt_m, 10.0);
  ASSERT_EQ(back->waypoint_count, 6U);
  EXPECT_EQ(back->fence_count, 2U);
  EXPECT_EQ(back->detected_count, 1U);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(back->waypoints[i].pos.east_m, m->waypoints[i].pos.east_m, 1e-6);
    EXPECT_NEAR(back->waypoints[i].pos.north_m, m->waypoints[i].pos.north_m, 1e-6);
    EXPECT_DOUBLE_EQ(back->waypoints[i].speed_limit_mps, m->waypoints[i].speed_limit_mps);
  }
}

TEST(ControlGeoJson, ForeignLineStringBecomesTheRouteAndItsStartTheDatum) {
  const std::string text = R"({"type":"FeatureCollection","features":[
    {"type":"Feature","properties":{"name":"drawn in QGIS"},
     "geometry":{"type":"LineString","coordinates":[[115.8178,-31.9805],[115.8188,-31.9805]]}},
    {"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":[]}}]})";
  auto m = std::make_unique<Map>();
  const Status s = parse_geojson(text, "qgis.geojson", *m);
  ASSERT_TRUE(s.ok()) << s.error;
  ASSERT_EQ(m->waypoint_count, 2U);
  EXPECT_DOUBLE_EQ(m->datum.lat_deg, -31.9805);
  EXPECT_NEAR(m->waypoints[0].pos.east_m, 0.0, 1e-9);
  EXPECT_NEAR(m->waypoints[1].pos.east_m, 94.5, 0.2);
}

TEST(ControlGeoJson, DeepNestingWithinTheFileBoundIsAnErrorNotACrash) {
  // 256 Ki levels: beyond any recursion an 8 MiB stack would survive.
  const std::string deep(1u << 18, '[');
  auto m = std::make_unique<Map>();
  const Status s = parse_geojson(deep, "deep.json", *m);
  EXPECT_FALSE(s.ok());
  const std::string closed = std::string(1u << 17, '[') + std::string(1u << 17, ']');
  EXPECT_NE(parse_geojson(closed, "deep.json", *m).error.find("not a GeoJSON"), std::string::npos);
}

TEST(ControlGeoJson, ErrorsSayWhereAndWhat) {
  auto m = std::make_unique<Map>();
  Status s =
      parse_geojson("{\n  \"type\": \"FeatureCollection\",\n  \"features\": [,]\n}", "a.json", *m);
  EXPECT_EQ(s.error.rfind("a.json:3:", 0), 0U) << s.error;

  s = parse_geojson(R"({"type":"Feature"})", "b.json", *m);
  EXPECT_NE(s.error.find("not a GeoJSON FeatureCollection"), std::string::npos) << s.error;

  s = parse_geojson(R"({"type":"FeatureCollection","features":[
      {"type":"Feature","properties":{"kind":"datum"},"geometry":{"type":"Point","coordinates":[0,0]}},
      {"type":"Feature","properties":{"kind":"waypoint"},"geometry":{"type":"Point","coordinates":[200,0]}}]})",
                    "c.json", *m);
  EXPECT_EQ(s.error, "c.json: feature 1: coordinates are not [longitude, latitude] in range");

  s = parse_geojson(R"({"type":"FeatureCollection","features":[
      {"type":"Feature","properties":{"kind":"cone"},"geometry":{"type":"Point","coordinates":[0,0]}}]})",
                    "d.json", *m);
  EXPECT_NE(s.error.find("feature 0: unknown kind 'cone'"), std::string::npos) << s.error;

  s = parse_geojson(R"({"type":"FeatureCollection","features":[
      {"type":"Feature","properties":{"speed_limit_mps":99},"geometry":{"type":"Point","coordinates":[0,0]}}]})",
                    "e.json", *m);
  EXPECT_NE(s.error.find("feature 0: waypoint: speed limit"), std::string::npos) << s.error;

  s = parse_geojson(R"({"type":"FeatureCollection","features":[{"type":"Feature",
      "geometry":{"type":"LineString"}}]})",
                    "g.json", *m);
  EXPECT_EQ(s.error, "g.json: feature 0: LineString without coordinates");
  s = parse_geojson(R"({"type":"FeatureCollection","features":[{"type":"Feature",
      "geometry":{"type":"Point","coordinates":[1e999,0]}}]})",
                    "h.json", *m);
  EXPECT_NE(s.error.find("h.json: "), std::string::npos) << s.error;
  s = parse_geojson(R"({"type":7,"features":[]})", "i.json", *m);
  EXPECT_EQ(s.error.rfind("i.json: ", 0), 0U) << s.error;

  s = parse_geojson(R"({"type":"FeatureCollection","features":[]})", "f.json", *m);
  EXPECT_NE(s.error.find("no datum"), std::string::npos) << s.error;
}

}  // namespace
}  // namespace fsae::control::map
