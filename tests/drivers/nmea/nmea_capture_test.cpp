// Replays the QStarz BT-Q818 capture (gpsd project regression file, 2010-06-03, 10 s at 1 Hz).
// Expected values are read off the file's text by hand:
//   GGA/RMC 145243.000 .. 145252.000, one per second; lat 3401.9764 N for the first three fixes,
//   3401.9765 N from 145246 on; lon 11744.8274 W throughout; RMC speed 0.01 kn at 145246 and
//   145252, else 0.00; course 119.27; date 030610; GGA altitude 234.7 m to 145246, then 234.8.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "drivers/stream_decoder.hpp"
#include "tests/drivers/nmea/nmea_test_util.hpp"
#include "tests/support/shared_files.hpp"

namespace fsae::drivers::nmea::test {
namespace {

// The real capture from the paper's GPS model, in the team's shared folder.
const std::string kCapture = fsae::test::shared_file("captures/qstarz-bt-q818.nmea");
constexpr double kMpsPerKnot = 1852.0 / 3600.0;
constexpr std::int64_t kSecond = 1'000'000'000;
constexpr std::int64_t k145243 = (14 * 3600 + 52 * 60 + 43) * kSecond;

std::string load() {
  std::ifstream in(kCapture, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(NmeaCapture, QstarzBtQ818EveryFix) {
  if (kCapture.empty()) {
    GTEST_SKIP() << "captures/qstarz-bt-q818.nmea not found in ../shared or /work/shared";
  }
  const std::string text = load();
  Parser parser;
  std::vector<Rmc> rmc;
  std::vector<Gga> gga;
  std::size_t gsa = 0, gsv = 0, errors = 0;
  parser.feed(bytes_of(text), [&](const auto& m) {
    using T = std::remove_cvref_t<decltype(m)>;
    if constexpr (std::is_same_v<T, Rmc>) rmc.push_back(m);
    if constexpr (std::is_same_v<T, Gga>) gga.push_back(m);
    if constexpr (std::is_same_v<T, Gsa>) ++gsa;
    if constexpr (std::is_same_v<T, Gsv>) ++gsv;
    if constexpr (std::is_same_v<T, ParseError>) ++errors;
  });
  ASSERT_EQ(rmc.size(), 10U);
  ASSERT_EQ(gga.size(), 10U);
  EXPECT_EQ(gsa, 10U);
  EXPECT_EQ(gsv, 30U);
  EXPECT_EQ(errors, 0U);
  EXPECT_EQ(parser.counters().errors(), 0U);
  EXPECT_EQ(parser.counters().frames, 60U);
  EXPECT_EQ(parser.counters().resyncs, 1U);  // the '#' header block

  for (std::size_t i = 0; i < 10; ++i) {
    SCOPED_TRACE(i);
    const std::int64_t t = k145243 + static_cast<std::int64_t>(i) * kSecond;
    const double lat = i < 3 ? 34.0 + 1.9764 / 60.0 : 34.0 + 1.9765 / 60.0;
    EXPECT_EQ(rmc[i].time_of_day_ns, t);
    EXPECT_EQ(gga[i].time_of_day_ns, t);
    EXPECT_TRUE(rmc[i].valid);
    EXPECT_EQ(rmc[i].date.year, 2010);
    EXPECT_EQ(rmc[i].date.month, 6);
    EXPECT_EQ(rmc[i].date.day, 3);
    EXPECT_NEAR(rmc[i].lat_deg, lat, 1e-12);
    EXPECT_NEAR(gga[i].lat_deg, lat, 1e-12);
    EXPECT_NEAR(rmc[i].lon_deg, -117.74712333333, 1e-10);
    EXPECT_NEAR(rmc[i].speed_mps, (i == 3 || i == 9) ? 0.01 * kMpsPerKnot : 0.0, 1e-12);
    EXPECT_TRUE(rmc[i].has_track);
    EXPECT_DOUBLE_EQ(rmc[i].track_deg, 119.27);
    EXPECT_EQ(rmc[i].faa_mode, 'D');
    EXPECT_EQ(gga[i].fix_quality, 2);
    EXPECT_EQ(gga[i].num_sats, 10);
    EXPECT_DOUBLE_EQ(gga[i].hdop, 0.87);
    EXPECT_DOUBLE_EQ(gga[i].alt_msl_m, i < 4 ? 234.7 : 234.8);
    EXPECT_DOUBLE_EQ(gga[i].geoid_sep_m, -33.2);
  }
}

TEST(NmeaCapture, DecoderGivesTheDocumentedFirstRmc) {
  if (kCapture.empty()) GTEST_SKIP() << "capture captures/qstarz-bt-q818.nmea not found";
  const std::string text = load();
  auto decoder = make_nmea_decoder();
  std::vector<std::string> rmc_lines;
  decoder->feed(bytes_of(text), [&](const nlohmann::ordered_json& j) {
    if (j["type"] == "RMC") rmc_lines.push_back(j.dump());
  });
  ASSERT_EQ(rmc_lines.size(), 10U);
  EXPECT_EQ(rmc_lines[0],
            R"({"type":"RMC","talker":"GP","time_utc":"2010-06-03T14:52:43.000Z","valid":true,)"
            R"("lat_deg":34.03294,"lon_deg":-117.74712333,"speed_mps":0.0,"track_deg":119.27})");
  // 145246: 34 + 1.9765/60 = 34.03294167 (rounded to 1e-8); 0.01 kn = 0.005144 m/s.
  EXPECT_EQ(rmc_lines[3],
            R"({"type":"RMC","talker":"GP","time_utc":"2010-06-03T14:52:46.000Z","valid":true,)"
            R"("lat_deg":34.03294167,"lon_deg":-117.74712333,"speed_mps":0.005144,)"
            R"("track_deg":119.27})");
}

}  // namespace
}  // namespace fsae::drivers::nmea::test
