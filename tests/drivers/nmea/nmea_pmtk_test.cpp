// PMTK builders against the checksums in protocols.md §3.6 and the range limits written again.
#include <gtest/gtest.h>

#include "drivers/nmea/pmtk.hpp"
#include "tests/drivers/nmea/nmea_test_util.hpp"

namespace fsae::drivers::nmea::test {
namespace {

TEST(NmeaPmtk, UpdateIntervalMatchesTheNotesAndItsRange) {
  EXPECT_EQ(pmtk220_update_interval(200)->view(), "$PMTK220,200*2C\r\n");  // 5 Hz, the car's
  EXPECT_EQ(pmtk220_update_interval(100)->view(), "$PMTK220,100*2F\r\n");
  EXPECT_EQ(pmtk220_update_interval(1000)->view(), "$PMTK220,1000*1F\r\n");
  EXPECT_EQ(pmtk220_update_interval(10000)->view(), sentence("PMTK220,10000"));
  EXPECT_FALSE(pmtk220_update_interval(99).has_value());
  EXPECT_FALSE(pmtk220_update_interval(10001).has_value());
  EXPECT_FALSE(pmtk220_update_interval(0).has_value());
  EXPECT_FALSE(pmtk220_update_interval(-200).has_value());
}

TEST(NmeaPmtk, BaudRates) {
  EXPECT_EQ(pmtk251_baud(115200)->view(), "$PMTK251,115200*1F\r\n");
  for (int baud : {0, 4800, 9600, 14400, 19200, 38400, 57600}) {
    EXPECT_EQ(pmtk251_baud(baud)->view(), sentence("PMTK251," + std::to_string(baud)));
  }
  for (int baud : {1, 2400, 9601, 230400, -9600}) EXPECT_FALSE(pmtk251_baud(baud).has_value());
}

TEST(NmeaPmtk, SentenceSelection) {
  SentenceRates r;
  r.rmc = r.vtg = r.gga = r.gsa = r.gsv = 1;
  EXPECT_EQ(pmtk314_sentence_output(r)->view(),
            "$PMTK314,0,1,1,1,1,1,0,0,0,0,0,0,0,0,0,0,0,0,0*29\r\n");
  SentenceRates s;
  s.gll = 1;
  s.gst = 2;
  s.zda = 3;
  s.mchn = 5;
  EXPECT_EQ(pmtk314_sentence_output(s)->view(),
            sentence("PMTK314,1,0,0,0,0,0,0,2,0,0,0,0,0,0,0,0,0,3,5"));
  s.gsv = 6;  // divisors are 0..5
  EXPECT_FALSE(pmtk314_sentence_output(s).has_value());
  EXPECT_EQ(pmtk314_restore_defaults().view(), sentence("PMTK314,-1"));
}

TEST(NmeaPmtk, BuiltCommandsParseBackAsWellFormed) {
  // The parser sees its own commands as well-formed proprietary sentences (unknown type).
  Parser parser;
  const std::string text =
      std::string(pmtk220_update_interval(200)->view()) + std::string(pmtk251_baud(115200)->view());
  EXPECT_TRUE(parse_all(parser, text).empty());
  EXPECT_EQ(parser.counters().unknown, 2U);
  EXPECT_EQ(parser.counters().errors(), 0U);
}

}  // namespace
}  // namespace fsae::drivers::nmea::test
