// Just inside and just outside every field limit, with the limits written again here
// (style.md §11), and the [drivers.nmea] parameters.
#include <gtest/gtest.h>

#include <string>

#include "tests/drivers/nmea/nmea_test_util.hpp"

namespace fsae::drivers::nmea::test {
namespace {

std::string rmc(const std::string& time, const std::string& lat, const std::string& lon,
                const std::string& date, const std::string& track = "1.0") {
  return sentence("GPRMC," + time + ",A," + lat + "," + lon + ",0.00," + track + "," + date +
                  ",,,A");
}

bool accepted(const std::string& text) {
  const auto items = parse_all(text);
  return items.size() == 1 && std::holds_alternative<Rmc>(items[0]);
}

TEST(NmeaBoundary, TimeOfDay) {
  EXPECT_TRUE(accepted(rmc("235959.999", "3401.9764,N", "11744.8274,W", "030610")));
  EXPECT_TRUE(accepted(rmc("235960", "3401.9764,N", "11744.8274,W", "311216")));  // leap second
  EXPECT_FALSE(accepted(rmc("235961", "3401.9764,N", "11744.8274,W", "030610")));
  EXPECT_FALSE(accepted(rmc("240000", "3401.9764,N", "11744.8274,W", "030610")));
  EXPECT_FALSE(accepted(rmc("236000", "3401.9764,N", "11744.8274,W", "030610")));
  EXPECT_TRUE(accepted(rmc("000000.123456789", "3401.9764,N", "11744.8274,W", "030610")));
  EXPECT_FALSE(accepted(rmc("000000.1234567891", "3401.9764,N", "11744.8274,W", "030610")));
  EXPECT_FALSE(accepted(rmc("000000.", "3401.9764,N", "11744.8274,W", "030610")));
}

TEST(NmeaBoundary, LatitudeAndLongitude) {
  EXPECT_TRUE(accepted(rmc("120000", "9000.0000,N", "18000.0000,E", "030610")));
  EXPECT_FALSE(accepted(rmc("120000", "9000.0001,N", "11744.8274,W", "030610")));
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "18000.0001,W", "030610")));
  EXPECT_TRUE(accepted(rmc("120000", "3459.9999,S", "11759.9999,W", "030610")));
  EXPECT_FALSE(accepted(rmc("120000", "3460.0000,S", "11744.8274,W", "030610")));
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "11760.0000,W", "030610")));
  EXPECT_TRUE(accepted(rmc("120000", "3401,N", "11744,W", "030610")));              // no decimals
  EXPECT_TRUE(accepted(rmc("120000", "3401.97641,N", "11744.82741,W", "030610")));  // 5
  EXPECT_FALSE(accepted(rmc("120000", "341.9764,N", "11744.8274,W", "030610")));    // width
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "1744.8274,W", "030610")));
}

TEST(NmeaBoundary, DatesAndTrack) {
  EXPECT_TRUE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "290224")));  // leap year
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "290223")));
  EXPECT_TRUE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "290200")));  // 2000: leap
  EXPECT_TRUE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "311210")));
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "310410")));  // 31 April
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "001210")));
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "011310")));
  EXPECT_TRUE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "030610", "360.0")));
  EXPECT_FALSE(accepted(rmc("120000", "3401.9764,N", "11744.8274,W", "030610", "360.1")));
  const auto y1999 = only<Rmc>(rmc("120000", "3401.9764,N", "11744.8274,W", "311299"));
  EXPECT_EQ(y1999.date.year, 1999);  // yy >= 80 -> 19yy
}

TEST(NmeaParams, DeclaredDefaultsAndTomlLoading) {
  const NmeaParams d = nmea_section().defaults();
  EXPECT_FALSE(d.lenient_checksum);
  EXPECT_EQ(d.max_sentence_chars, 96);
  NmeaParams p{};
  config::Loader loader;
  loader.bind(nmea_section(), p);
  loader.load_string("[drivers.nmea]\nlenient_checksum = true\nmax_sentence_chars = 82\n", "t");
  EXPECT_TRUE(p.lenient_checksum);
  EXPECT_EQ(p.max_sentence_chars, 82);
  EXPECT_THROW(loader.load_string("[drivers.nmea]\nmax_sentence_chars = 129\n", "t"),
               config::ConfigError);
  EXPECT_THROW(loader.load_string("[drivers.nmea]\nmax_sentence_chars = 15\n", "t"),
               config::ConfigError);
  EXPECT_NO_THROW(loader.load_string("[drivers.nmea]\nmax_sentence_chars = 128\n", "t"));
  // The largest setting fits the parser's fixed buffer.
  Parser big(p);
  std::string body = "GPXXX,";
  body.append(128 - 6 - body.size(), '1');
  EXPECT_TRUE(parse_all(big, sentence(body)).empty());
  EXPECT_EQ(big.counters().unknown, 1U);
}

}  // namespace
}  // namespace fsae::drivers::nmea::test
