// The Map JSON: a round trip keeps every field; each bad field is named; bounds just inside
// and just outside (speed limit 30 m/s, range 20 km from the datum, written again here).
#include "operator/map_json.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace fsae::op {
namespace {

nlohmann::json small_map() {
  return {
      {"closed", true},
      {"datum", {{"lat_deg", -31.98}, {"lon_deg", 115.81}, {"alt_m", 20}}},
      {"waypoints",
       {{{"east_m", 0}, {"north_m", 0}, {"speed_limit_mps", 4}}, {{"east_m", 0}, {"north_m", 10}}}},
      {"fence_posts", {{{"east_m", 5}, {"north_m", 5}}}}};
}

TEST(MapJson, RoundTripsEveryField) {
  auto m = std::make_unique<msg::Map>();
  ASSERT_TRUE(map_from_json(small_map(), *m).ok());
  EXPECT_TRUE(m->closed);
  EXPECT_TRUE(m->has_datum);
  EXPECT_EQ(m->waypoint_count, 2U);
  EXPECT_EQ(m->waypoints[0].speed_limit_mps, 4.0);
  EXPECT_EQ(m->fence_count, 1U);
  const nlohmann::json back = nlohmann::json::parse(map_to_json("x", *m).dump());
  auto m2 = std::make_unique<msg::Map>();
  nlohmann::json body = back;
  ASSERT_TRUE(map_from_json(body, *m2).ok());
  EXPECT_EQ(back["name"], "x");
  EXPECT_EQ(m2->waypoints[1].pos.north_m, 10.0);
  EXPECT_EQ(m2->datum.alt_m, 20.0);
}

TEST(MapJson, BoundsJustInsideAndJustOutside) {
  auto m = std::make_unique<msg::Map>();
  nlohmann::json j = small_map();
  j["waypoints"][0]["speed_limit_mps"] = 30.0;
  EXPECT_TRUE(map_from_json(j, *m).ok());
  j["waypoints"][0]["speed_limit_mps"] = 30.001;
  const auto s = map_from_json(j, *m);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error.rfind("waypoints[0]", 0), 0U) << s.error;
  j = small_map();
  j["waypoints"][1]["east_m"] = 19'999.0;
  EXPECT_TRUE(map_from_json(j, *m).ok());
  j["waypoints"][1]["east_m"] = 20'001.0;
  EXPECT_FALSE(map_from_json(j, *m).ok());
}

TEST(MapJson, EachBadFieldIsNamed) {
  auto m = std::make_unique<msg::Map>();
  const auto named = [&](nlohmann::json j, const std::string& field) {
    const auto s = map_from_json(j, *m);
    return !s.ok() && s.error.find(field) != std::string::npos;
  };
  nlohmann::json j = small_map();
  j["waypoints"][1]["north_m"] = "ten";
  EXPECT_TRUE(named(j, "waypoints[1].north_m"));
  j = small_map();
  j["waypoints"] = "none";
  EXPECT_TRUE(named(j, "waypoints: expected an array"));
  j = small_map();
  j["datum"].erase("lon_deg");
  EXPECT_TRUE(named(j, "datum.lon_deg: missing"));
  j = small_map();
  j["fence_posts"][0] = 3;
  EXPECT_TRUE(named(j, "fence_posts[0]: expected an object"));
  j = small_map();
  j["extra"] = 1;
  EXPECT_TRUE(named(j, "extra: unknown field"));
  EXPECT_TRUE(named(nlohmann::json::array(), "map: expected a JSON object"));
}

TEST(MapJson, NamesAreFileNamesAndNothingMore) {
  EXPECT_TRUE(valid_map_name("paper-loop_2"));
  EXPECT_FALSE(valid_map_name(""));
  EXPECT_FALSE(valid_map_name("../etc"));
  EXPECT_FALSE(valid_map_name("a.b"));
  EXPECT_TRUE(valid_map_name(std::string(64, 'a')));
  EXPECT_FALSE(valid_map_name(std::string(65, 'a')));
}

}  // namespace
}  // namespace fsae::op
