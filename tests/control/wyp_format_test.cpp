#include "control/map/wyp_format.hpp"

#include <gtest/gtest.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace fsae::control::map {
namespace {

// The UWA datum of the original (Control constructor).
constexpr double kLat0 = -31.980569;
constexpr double kLon0 = 115.817807;

std::unique_ptr<Map> parse_ok(const std::string& text) {
  auto m = std::make_unique<Map>();
  const Status s = parse_wyp(text, "t.wyp", *m);
  EXPECT_TRUE(s.ok()) << s.error;
  return m;
}

std::string parse_error(const std::string& text) {
  auto m = std::make_unique<Map>();
  const Status s = parse_wyp(text, "t.wyp", *m);
  EXPECT_FALSE(s.ok()) << "accepted:\n" << text;
  return s.error;
}

TEST(ControlWyp, Version2RoundTripKeepsEverything) {
  auto m = parse_ok(
      "# a comment\n"
      "V,2\n"
      "D,-31.980569,115.817807,12.5   # trailing comment\n"
      "C,1\n"
      "\n"
      "0,-31.98,115.8179\n"
      "1,-31.9799,115.818,4.5\n"
      "F0,-31.9801,115.8181\n"
      "I0,-31.9802,115.8182\n");
  EXPECT_EQ(m->waypoint_count, 2U);
  EXPECT_EQ(m->fence_count, 1U);
  EXPECT_EQ(m->detected_count, 1U);
  EXPECT_TRUE(m->closed);
  EXPECT_DOUBLE_EQ(m->datum.alt_m, 12.5);
  EXPECT_DOUBLE_EQ(m->waypoints[1].speed_limit_mps, 4.5);
  EXPECT_DOUBLE_EQ(m->waypoints[0].speed_limit_mps, 0.0);

  std::string text;
  ASSERT_TRUE(format_wyp(*m, WypVersion::v2, text).ok());
  auto back = parse_ok(text);
  ASSERT_EQ(back->waypoint_count, 2U);
  EXPECT_TRUE(back->closed);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(back->waypoints[i].pos.east_m, m->waypoints[i].pos.east_m, 1e-6);
    EXPECT_NEAR(back->waypoints[i].pos.north_m, m->waypoints[i].pos.north_m, 1e-6);
  }
  EXPECT_NEAR(back->fence_posts[0].east_m, m->fence_posts[0].east_m, 1e-6);
  EXPECT_NEAR(back->detected_posts[0].north_m, m->detected_posts[0].north_m, 1e-6);
}

TEST(ControlWyp, PositionsAreLocalCartesianAtTheDatum) {
  auto m = parse_ok("V,2\nD,-31.980569,115.817807\n0,-31.980569,115.818807\n");
  GeographicLib::LocalCartesian lc(kLat0, kLon0, 0.0);
  double x = 0, y = 0, z = 0;
  lc.Forward(kLat0, kLon0 + 0.001, 0.0, x, y, z);
  EXPECT_NEAR(m->waypoints[0].pos.east_m, x, 1e-6);
  EXPECT_NEAR(m->waypoints[0].pos.north_m, y, 1e-6);
  // 0.001 deg of longitude at 32 S is about 94.5 m.
  EXPECT_NEAR(m->waypoints[0].pos.east_m, 94.5, 0.2);
}

// The original's projection, written out again here: y = R 2pi (lat - lat0) / 360,
// x = R cos(|lat| read as radians) 2pi (lon - lon0) / 360, R = 6371 km.
double legacy_x(double lat, double lon) {
  return 6371000.0 * std::cos(std::fabs(lat)) * 2.0 * std::numbers::pi * (lon - kLon0) / 360.0;
}
double legacy_y(double lat) {
  return 6371000.0 * 2.0 * std::numbers::pi * (lat - kLat0) / 360.0;
}

TEST(ControlWyp, LegacyFileIsImportedThroughTheOriginalProjection) {
  const double lat = kLat0 + 0.0004;
  const double lon = kLon0 + 0.0012;
  const std::string text = "D,-31.980569,115.817807\n0," + std::to_string(legacy_x(lat, lon)) +
                           "," + std::to_string(legacy_y(lat)) + "\nF0,0,0\n";
  auto m = parse_ok(text);
  GeographicLib::LocalCartesian lc(kLat0, kLon0, 0.0);
  double x = 0, y = 0, z = 0;
  lc.Forward(lat, lon, 0.0, x, y, z);
  // to_std::string keeps 6 decimals (1 um), so the recovered point is within a millimetre.
  EXPECT_NEAR(m->waypoints[0].pos.east_m, x, 1e-3);
  EXPECT_NEAR(m->waypoints[0].pos.north_m, y, 1e-3);
  // The legacy x differs from the true east offset (0.4 % here): the import is not a copy.
  EXPECT_GT(std::fabs(legacy_x(lat, lon) - x), 0.3);
  EXPECT_NEAR(m->fence_posts[0].east_m, 0.0, 1e-9);
}

TEST(ControlWyp, LegacyWriterProducesTheOriginalFormat) {
  auto m = parse_ok("V,2\nD,-31.980569,115.817807\n0,-31.9801,115.8190\n");
  std::string text;
  ASSERT_TRUE(format_wyp(*m, WypVersion::v1_legacy, text).ok());
  EXPECT_EQ(text.find('#'), std::string::npos) << "the original loader throws on comments";
  EXPECT_EQ(text.rfind("D,", 0), 0U);
  auto back = parse_ok(text);
  EXPECT_NEAR(back->waypoints[0].pos.east_m, m->waypoints[0].pos.east_m, 1e-6);
  EXPECT_NEAR(back->waypoints[0].pos.north_m, m->waypoints[0].pos.north_m, 1e-6);
}

TEST(ControlWyp, LegacyWriterRefusesWhatItCannotStore) {
  auto m = parse_ok("V,2\nD,-31.98,115.81\nC,1\n0,-31.98,115.811\n");
  std::string text;
  EXPECT_NE(format_wyp(*m, WypVersion::v1_legacy, text).error.find("closed"), std::string::npos);
  m->closed = false;
  m->waypoints[0].speed_limit_mps = 3.0;
  EXPECT_NE(format_wyp(*m, WypVersion::v1_legacy, text).error.find("speed"), std::string::npos);
}

struct BadCase {
  const char* text;
  const char* where;  // "t.wyp:<line>:" expected at the front
  const char* what;   // expected somewhere in the message
};

TEST(ControlWyp, ErrorsNameFileLineAndProblem) {
  const BadCase cases[] = {
      {"D,1,2\n0,abc,3\n", "t.wyp:2:", "not a finite number"},
      {"D,1,2\n\n# c\n0,1\n", "t.wyp:4:", "needs 3 or 4 fields"},
      {"0,1,2\nD,1,2\n", "t.wyp:1:", "before the datum"},
      {"D,1,2\nD,1,2\n", "t.wyp:2:", "second datum"},
      {"D,95,2\n", "t.wyp:1:", "latitude"},
      {"V,4\nD,1,2\n", "t.wyp:1:", "unsupported version"},
      {"D,1,2\nV,2\n", "t.wyp:2:", "before every other record"},
      {"D,1,2\nC,1\n", "t.wyp:2:", "needs version 2"},
      {"V,2\nD,1,2\nC,yes\n", "t.wyp:3:", "C,0"},
      {"V,2\nD,1,2\n0,1,2,3,4,5,6\n", "t.wyp:3:", "too many fields"},
      {"V,2\nD,1,2\nX1,1,2\n", "t.wyp:3:", "unknown record"},
      {"V,2\nD,1,2\n0,91,2\n", "t.wyp:3:", "out of range"},
      {"V,2\nD,1,2\nF0,1,2,3\n", "t.wyp:3:", "needs 3"},
      {"V,2\nD,1,2\n0,1,2,30.5\n", "t.wyp:3:", "speed limit"},
      {"V,2\nD,1,2\n0,1,2,-1\n", "t.wyp:3:", "speed limit"},
      {"V,2\nD,1,2\n0,1,2,nan\n", "t.wyp:3:", "not a finite number"},
      {"D,1,2\n0,1e400,2\n", "t.wyp:2:", "not a finite number"},
      // 20.1 km east of the datum in the flat projection.
      {"D,0,0\n0,20100,0\n", "t.wyp:2:", "from the datum"},
  };
  for (const auto& c : cases) {
    const std::string e = parse_error(c.text);
    EXPECT_EQ(e.rfind(c.where, 0), 0U) << c.text << " -> " << e;
    EXPECT_NE(e.find(c.what), std::string::npos) << c.text << " -> " << e;
  }
  EXPECT_EQ(parse_error("# only a comment\n"), "t.wyp: no datum line (D,<lat>,<lon>)");
}

TEST(ControlWyp, SpeedLimitAndRangeBoundaries) {
  // 30 m/s is the largest limit, 20 km the largest range (the limits written again here).
  EXPECT_EQ(parse_ok("V,2\nD,1,2\n0,1,2,30\n")->waypoints[0].speed_limit_mps, 30.0);
  EXPECT_EQ(parse_ok("D,0,0\n0,19900,0\n")->waypoint_count, 1U);
}

TEST(ControlWyp, CapacityIsBoundedWithTheLineOfTheFirstExtraPoint) {
  std::string text = "V,2\nD,1,2\n";
  for (int i = 0; i < 4096; ++i) text += std::to_string(i) + ",1.0001,2.0001\n";
  auto m = parse_ok(text);
  EXPECT_EQ(m->waypoint_count, 4096U);
  text += "4096,1.0001,2.0001\n";
  const std::string e = parse_error(text);
  EXPECT_EQ(e.rfind("t.wyp:4099:", 0), 0U) << e;
  EXPECT_NE(e.find("at most 4096"), std::string::npos) << e;

  std::string fences = "V,2\nD,1,2\n";
  for (int i = 0; i <= 1024; ++i) fences += "F" + std::to_string(i) + ",1.0001,2.0001\n";
  EXPECT_NE(parse_error(fences).find("t.wyp:1027: fence post: too many"), std::string::npos);
}

TEST(ControlWyp, ToleratesCarriageReturnsSpacesAndNoFinalNewline) {
  auto m = parse_ok("V,2\r\n D , 1 , 2 \r\n0, 1.001 ,2.001\r\nF3,+1.002,2.002");
  EXPECT_EQ(m->waypoint_count, 1U);
  EXPECT_EQ(m->fence_count, 1U);
}

}  // namespace
}  // namespace fsae::control::map
