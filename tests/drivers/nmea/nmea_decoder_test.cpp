// make_nmea_decoder(): JSON field names and formats for fsae-decode.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivers/stream_decoder.hpp"
#include "tests/drivers/nmea/nmea_test_util.hpp"

namespace fsae::drivers::nmea::test {
namespace {

std::vector<std::string> decode(const std::string& text) {
  auto decoder = make_nmea_decoder();
  std::vector<std::string> lines;
  decoder->feed(bytes_of(text),
                [&](const nlohmann::ordered_json& j) { lines.push_back(j.dump()); });
  return lines;
}

TEST(NmeaDecoder, RmcExactly) {
  const auto lines =
      decode(sentence("GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.00,119.27,030610,,,D"));
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(lines[0],
            R"({"type":"RMC","talker":"GP","time_utc":"2010-06-03T14:52:43.000Z","valid":true,)"
            R"("lat_deg":34.03294,"lon_deg":-117.74712333,"speed_mps":0.0,"track_deg":119.27})");
}

TEST(NmeaDecoder, RmcNullsForEmptyTrackAndMissingDate) {
  const auto lines = decode(sentence("GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,,,,A") +
                            sentence("GPRMC,,V,,,,,,,,,,N"));
  ASSERT_EQ(lines.size(), 2U);
  // 44 + 4.13993/60 = 44.06899883; 0.146 kn * 1852/3600 = 0.07510889 m/s.
  EXPECT_EQ(lines[0],
            R"({"type":"RMC","talker":"GN","time_utc":null,"valid":true,"lat_deg":44.06899883,)"
            R"("lon_deg":-121.31433717,"speed_mps":0.075109,"track_deg":null})");
  EXPECT_EQ(lines[1], R"({"type":"RMC","talker":"GP","time_utc":null,"valid":false,"lat_deg":null,)"
                      R"("lon_deg":null,"speed_mps":null,"track_deg":null})");
}

TEST(NmeaDecoder, GgaWithTimeOfDay) {
  const auto lines = decode(
      sentence("GPGGA,145243.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000"));
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(lines[0],
            R"({"type":"GGA","talker":"GP","time_utc":"14:52:43.000Z","lat_deg":34.03294,)"
            R"("lon_deg":-117.74712333,"fix_quality":2,"num_sats":10,"hdop":0.87,)"
            R"("alt_msl_m":234.7,"geoid_sep_m":-33.2,"dgps_age_s":0.0,"dgps_station":0})");
}

TEST(NmeaDecoder, OtherTypes) {
  const auto lines = decode(
      sentence("GPVTG,,T,,M,,N,36.0,K,A") + sentence("GPGSA,A,3,14,09,,,,,,,,,,,1.58,0.87,1.31") +
      sentence("GPGSV,1,1,02,14,86,335,41.5,22,54,049,") +
      sentence("GPGST,024603.00,3.2,6.6,4.7,47.3,5.8,5.6,") + sentence("PMTK001,220,3"));
  ASSERT_EQ(lines.size(), 5U);
  EXPECT_EQ(
      lines[0],
      R"({"type":"VTG","talker":"GP","track_deg":null,"track_mag_deg":null,"speed_mps":10.0})");
  EXPECT_EQ(lines[1],
            R"({"type":"GSA","talker":"GP","fix_type":3,"prns":[14,9],"pdop":1.58,"hdop":0.87,)"
            R"("vdop":1.31})");
  EXPECT_EQ(lines[2],
            R"({"type":"GSV","talker":"GP","sentence_number":1,"total_sentences":1,)"
            R"("sats_in_view":2,"satellites":[{"prn":14,"elevation_deg":86.0,"azimuth_deg":335.0,)"
            R"("snr_db":41.5},{"prn":22,"elevation_deg":54.0,"azimuth_deg":49.0,"snr_db":null}]})");
  EXPECT_EQ(lines[3],
            R"({"type":"GST","talker":"GP","time_utc":"02:46:03.000Z","rms_m":3.2,)"
            R"("sigma_major_m":6.6,"sigma_minor_m":4.7,"orientation_deg":47.3,"sigma_lat_m":5.8,)"
            R"("sigma_lon_m":5.6,"sigma_alt_m":null})");
  EXPECT_EQ(lines[4], R"({"type":"PMTK001","command":220,"flag":3,"flag_name":"success"})");
}

TEST(NmeaDecoder, ErrorsCarryTheFrameOffset) {
  const std::string good = sentence("GPVTG,,T,,M,,N,36.0,K,A");
  auto decoder = make_nmea_decoder();
  std::vector<std::string> lines;
  const std::string text = "xy" + good + "$GPVTG,,T,,M,,N,36.0,K,A*00\r\n";
  decoder->feed(bytes_of(text),
                [&](const nlohmann::ordered_json& j) { lines.push_back(j.dump()); });
  ASSERT_EQ(lines.size(), 2U);
  EXPECT_EQ(lines[1], R"({"type":"error","reason":"bad checksum","offset":)" +
                          std::to_string(2 + good.size()) + "}");
  EXPECT_EQ(decoder->counters().checksum_errors, 1U);
  EXPECT_EQ(decoder->counters().frames, 1U);
  EXPECT_EQ(decoder->counters().discarded_bytes, 2U);
}

}  // namespace
}  // namespace fsae::drivers::nmea::test
