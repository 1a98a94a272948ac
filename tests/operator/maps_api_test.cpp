// The map store through a real fsae-operator (operator/API.md "Maps"): save, reload, versions
// kept; malformed or invalid maps refused 400 naming the field with the store unchanged; a
// legacy .wyp imported; GeoJSON exported; the preview from the car's own code, with its
// validation errors and the places the car cannot drive.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/operator/operator_rig.hpp"

namespace fsae::op::test {
namespace {

class MapsApi : public ::testing::Test {
 protected:
  void SetUp() override {
    rig_.start_operator();
    console_ = Console(rig_.port());
    ASSERT_EQ(console_.login(kPassword).status, 200);
  }
  std::string stored(const std::string& name) const {
    std::stringstream s;
    s << std::ifstream(rig_.map_dir() / (name + ".wyp")).rdbuf();
    return s.str();
  }
  Rig rig_;
  Console console_{0};
};

TEST_F(MapsApi, SaveReloadAndEverySaveKeepsThePreviousVersion) {
  nlohmann::json map = example_map_json();
  Http saved = console_.send("PUT", "/api/maps/loop", map.dump());
  ASSERT_EQ(saved.status, 200) << saved.body;
  EXPECT_EQ(saved.json()["versions"], 1);
  // Move a waypoint 2 m east and save again.
  const double east_m = map["waypoints"][3]["east_m"].get<double>() + 2.0;
  map["waypoints"][3]["east_m"] = east_m;
  saved = console_.send("PUT", "/api/maps/loop", map.dump());
  ASSERT_EQ(saved.status, 200) << saved.body;
  EXPECT_EQ(saved.json()["versions"], 2);
  EXPECT_TRUE(std::filesystem::exists(rig_.map_dir() / "loop.versions" / "1.wyp"));
  const nlohmann::json back = console_.get("/api/maps/loop").json();
  // The store keeps latitude and longitude (.wyp v2): metres come back to a millimetre.
  EXPECT_NEAR(back["waypoints"][3]["east_m"].get<double>(), east_m, 1e-3);
  EXPECT_EQ(back["waypoints"].size(), map["waypoints"].size());
  EXPECT_EQ(back["closed"], true);
  const nlohmann::json list = console_.get("/api/maps").json();
  ASSERT_EQ(list.size(), 1U);
  EXPECT_EQ(list[0]["name"], "loop");
  EXPECT_EQ(list[0]["versions"], 2);
  EXPECT_EQ(list[0]["waypoints"], map["waypoints"].size());
  EXPECT_EQ(console_.get("/api/maps/none").status, 404);
}

TEST_F(MapsApi, MalformedOrInvalidMapsAre400NamingTheFieldAndTheStoreIsUnchanged) {
  const nlohmann::json good = example_map_json();
  ASSERT_EQ(console_.send("PUT", "/api/maps/loop", good.dump()).status, 200);
  const std::string before = stored("loop");
  struct Case {
    nlohmann::json body;
    std::string field;
  };
  std::vector<Case> cases;
  nlohmann::json j = good;
  j["waypoints"][2]["east_m"] = "three";
  cases.push_back({j, "waypoints[2].east_m"});
  j = good;
  j["waypoints"][1].erase("north_m");
  cases.push_back({j, "waypoints[1].north_m"});
  j = good;
  // kMaxSpeedLimit_mps is 30 (the car's 80 km/h), written again here: just over it.
  j["waypoints"][0]["speed_limit_mps"] = 30.01;
  cases.push_back({j, "waypoints[0]"});
  j = good;
  j["closed"] = "yes";
  cases.push_back({j, "closed"});
  j = good;
  j["datum"]["lat_deg"] = 123.0;
  cases.push_back({j, "datum"});
  j = good;
  j["fence_posts"][0]["east_m"] = 25'000.0;  // past kMaxRangeFromDatum_m = 20 km
  cases.push_back({j, "fence_posts[0]"});
  j = good;
  j["colour"] = "red";
  cases.push_back({j, "colour"});
  for (const Case& c : cases) {
    const Http h = console_.send("PUT", "/api/maps/loop", c.body.dump());
    EXPECT_EQ(h.status, 400) << c.field << ": " << h.body;
    EXPECT_NE(h.json()["error"].get<std::string>().find(c.field), std::string::npos)
        << "expected the error to name " << c.field << ": " << h.body;
  }
  const Http not_json = console_.send("PUT", "/api/maps/loop", "{\"waypoints\": [");
  EXPECT_EQ(not_json.status, 400);
  EXPECT_NE(not_json.body.find("body"), std::string::npos) << not_json.body;
  EXPECT_EQ(stored("loop"), before) << "no refusal changed the stored map";
  EXPECT_FALSE(std::filesystem::exists(rig_.map_dir() / "loop.versions"))
      << "no refusal kept a version";
}

TEST_F(MapsApi, ALegacyWypIsImportedAndExportedAsGeoJson) {
  std::stringstream text;
  text << std::ifstream("config/maps/example-legacy.wyp").rdbuf();
  const Http imported =
      console_.post("/api/maps/import", {{"name", "legacy"}, {"wyp", text.str()}});
  ASSERT_EQ(imported.status, 200) << imported.body;
  EXPECT_GE(imported.json()["waypoints"].size(), 2U);
  const Http geo = console_.get("/api/maps/legacy/geojson");
  ASSERT_EQ(geo.status, 200);
  const nlohmann::json g = geo.json();
  EXPECT_EQ(g["type"], "FeatureCollection");
  const Http bad =
      console_.post("/api/maps/import", {{"name", "bad"}, {"wyp", "V,2\nnot a map\n"}});
  EXPECT_EQ(bad.status, 400);
  EXPECT_NE(bad.body.find("wyp:2"), std::string::npos) << "file:line of the parser: " << bad.body;
  const Http bad_name = console_.post("/api/maps/import", {{"name", "../x"}, {"wyp", text.str()}});
  EXPECT_EQ(bad_name.status, 400);
  EXPECT_NE(bad_name.body.find("name"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(rig_.map_dir() / "bad.wyp"));
}

TEST_F(MapsApi, ThePreviewGivesTheSplineSpeedsAndFlagsWhatTheCarCannotDrive) {
  nlohmann::json map = example_map_json();
  const Http ok = console_.post("/api/maps/preview", map);
  ASSERT_EQ(ok.status, 200) << ok.body;
  const nlohmann::json p = ok.json();
  EXPECT_TRUE(p["errors"].empty()) << p["errors"];
  EXPECT_TRUE(p["infeasible"].empty()) << "the example's 10 m corners are drivable";
  ASSERT_GT(p["spline"].size(), map["waypoints"].size());
  double top_mps = 0;
  for (const auto& s : p["spline"]) top_mps = std::max(top_mps, s["speed_mps"].get<double>());
  EXPECT_GT(top_mps, 0.0);
  EXPECT_GT(p["lap_s"].get<double>(), 0.0);
  // A hairpin: one waypoint 1 m beside the previous and back, far tighter than the car's
  // least turning radius (1.6 m / tan 24 deg = 3.6 m by control's defaults).
  nlohmann::json hairpin = map;
  hairpin["closed"] = false;
  hairpin["waypoints"] = {{{"east_m", 0}, {"north_m", 0}},
                          {{"east_m", 0}, {"north_m", 10}},
                          {{"east_m", 1}, {"north_m", 10.5}},
                          {{"east_m", 2}, {"north_m", 10}},
                          {{"east_m", 2}, {"north_m", 0}}};
  const nlohmann::json tight = console_.post("/api/maps/preview", hairpin).json();
  ASSERT_FALSE(tight["infeasible"].empty()) << tight.dump();
  EXPECT_NE(tight["infeasible"][0]["why"].get<std::string>().find("turn radius"),
            std::string::npos);
  nlohmann::json one = map;
  one["waypoints"] = {{{"east_m", 0}, {"north_m", 0}}};
  const nlohmann::json short_map = console_.post("/api/maps/preview", one).json();
  ASSERT_EQ(short_map["errors"].size(), 1U);
  EXPECT_NE(short_map["errors"][0].get<std::string>().find("waypoints"), std::string::npos);
  nlohmann::json bad = map;
  bad["waypoints"][4]["north_m"] = nullptr;
  const nlohmann::json invalid = console_.post("/api/maps/preview", bad).json();
  ASSERT_EQ(invalid["errors"].size(), 1U);
  EXPECT_NE(invalid["errors"][0].get<std::string>().find("waypoints[4].north_m"),
            std::string::npos);
}

// Road edges on every waypoint: the preview draws the racing line the save stores (the same
// C++, control/racing/map_line.hpp), and the curve it previews is the line's.
TEST_F(MapsApi, EdgesGiveARacingLineInThePreviewAndTheSavedMap) {
  nlohmann::json map = example_map_json();
  map.erase("name");
  for (auto& w : map["waypoints"]) {
    w["left_edge_m"] = 3.0;
    w["right_edge_m"] = 3.0;
  }
  const nlohmann::json plain = console_.post("/api/maps/preview", example_map_json()).json();
  EXPECT_TRUE(plain["racing_line"].empty());
  const nlohmann::json p = console_.post("/api/maps/preview", map).json();
  EXPECT_TRUE(p["errors"].empty()) << p["errors"];
  ASSERT_GT(p["racing_line"].size(), 10U);
  EXPECT_GT(p["racing_line_lap_s"].get<double>(), 0.0);
  const Http saved = console_.send("PUT", "/api/maps/edged", map.dump());
  ASSERT_EQ(saved.status, 200) << saved.body;
  EXPECT_NE(stored("edged").find("\nV,3\n"), std::string::npos);
  const nlohmann::json back = console_.get("/api/maps/edged").json();
  EXPECT_EQ(back["racing_line"].size(), p["racing_line"].size());
  EXPECT_DOUBLE_EQ(back["waypoints"][2]["left_edge_m"].get<double>(), 3.0);
  // One waypoint's edges unknown among edged ones (a recording whose lidar missed them): saved
  // as the centre-line map it is, with no line and the reason naming the waypoint.
  map["waypoints"][3]["left_edge_m"] = 0.0;
  const Http gap = console_.send("PUT", "/api/maps/gap", map.dump());
  ASSERT_EQ(gap.status, 200) << gap.body;
  const nlohmann::json gap_reply = nlohmann::json::parse(gap.body);
  EXPECT_NE(gap_reply["racing_line_note"].get<std::string>().find("waypoint 3"), std::string::npos)
      << gap.body;
  EXPECT_TRUE(console_.get("/api/maps/gap").json()["racing_line"].empty());
  EXPECT_FALSE(saved.body.find("racing_line_note") != std::string::npos)
      << "a map with every edge has no note";
  // 0.9 m each side is under the 2 m the car and its margins need: refused, nothing stored.
  for (auto& w : map["waypoints"]) w["left_edge_m"] = w["right_edge_m"] = 0.9;
  const Http narrow = console_.send("PUT", "/api/maps/narrow", map.dump());
  EXPECT_EQ(narrow.status, 400);
  EXPECT_NE(narrow.body.find("narrower than the car"), std::string::npos) << narrow.body;
  EXPECT_FALSE(std::filesystem::exists(rig_.map_dir() / "narrow.wyp"));
  map["waypoints"][1]["left_edge_m"] = -1.0;
  const Http negative = console_.send("PUT", "/api/maps/narrow", map.dump());
  EXPECT_EQ(negative.status, 400);
  EXPECT_NE(negative.body.find("waypoints[1]: left edge"), std::string::npos) << negative.body;
}

// fsae-operator reads [control.racing] as fsae-map does: with a 2.4 m edge margin the same
// 6 m road is narrower than the 1.4 m car plus its margins, and the save says so.
TEST(MapsApiConfig, TheSavedLineFollowsControlRacingFromTheConfig) {
  Rig rig;
  rig.start_operator({"control.racing.edge_margin_m=2.4"});
  Console console(rig.port());
  ASSERT_EQ(console.login(kPassword).status, 200);
  nlohmann::json map = example_map_json();
  map.erase("name");
  for (auto& w : map["waypoints"]) w["left_edge_m"] = w["right_edge_m"] = 3.0;
  const Http saved = console.send("PUT", "/api/maps/edged", map.dump());
  EXPECT_EQ(saved.status, 400) << saved.body;
  EXPECT_NE(saved.body.find("margin 2.4"), std::string::npos) << saved.body;
}

}  // namespace
}  // namespace fsae::op::test
