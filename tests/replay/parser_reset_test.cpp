// reset() on each stream parser (and the GPS epoch assembler): what a reader calls after a
// device's start-up, and fsae-replay at the capture's "stream starts here" marker. A part frame
// before the reset must not join the bytes after it, offsets restart at 0, counters are kept.
// (The IBEO parser's reset() is tested in tests/drivers/ibeo/ibeo_framing_test.cpp.)
#include <gtest/gtest.h>

#include <cstdio>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/nmea/gps_epoch.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/xsens/xbus.hpp"
#include "drivers/xsens/xsens_parser.hpp"

namespace fsae::drivers {
namespace {

std::span<const std::uint8_t> bytes(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

std::string sentence(const std::string& content) {
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", nmea::xor_checksum(content));
  return "$" + content + tail;
}

const std::string kGga = "GPGGA,123519.00,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,";

struct NmeaSeen {
  int gga = 0, errors = 0;
  std::uint64_t error_offset = 99;
};

NmeaSeen feed(nmea::Parser& p, const std::string& s) {
  NmeaSeen seen;
  p.feed(bytes(s), [&](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    if constexpr (std::is_same_v<M, nmea::Gga>) ++seen.gga;
    if constexpr (std::is_same_v<M, nmea::ParseError>) {
      ++seen.errors;
      seen.error_offset = m.offset;
    }
  });
  return seen;
}

TEST(ParserReset, NmeaDropsThePartSentenceAndCountsOffsetsFromZero) {
  nmea::Parser without;
  (void)feed(without, "$GPGGA,1235");
  EXPECT_EQ(feed(without, sentence(kGga)).errors, 1) << "without reset the part ends truncated";

  nmea::Parser p;
  (void)feed(p, "$GPGGA,1235");
  p.reset();
  const NmeaSeen good = feed(p, sentence(kGga));
  EXPECT_EQ(good.gga, 1);
  EXPECT_EQ(good.errors, 0);
  EXPECT_EQ(p.counters().malformed, 0U);
  p.reset();
  std::string bad = sentence(kGga);
  bad[bad.size() - 3] = bad[bad.size() - 3] == '0' ? '1' : '0';  // wrong checksum digit
  const NmeaSeen error = feed(p, bad);
  EXPECT_EQ(error.errors, 1);
  EXPECT_EQ(error.error_offset, 0U) << "offsets restart at the reset";
  EXPECT_EQ(p.counters().bytes, 11 + 2 * sentence(kGga).size()) << "counters are kept";
}

TEST(ParserReset, XsensDropsThePartFrameAndCountsOffsetsFromZero) {
  const xsens::TxFrame frame = xsens::build_frame(xsens::mid::kWakeUpAck, {});
  const auto part = frame.span().first(3);
  const auto replies = [&](xsens::XsensParser& p, std::vector<std::uint64_t>& offsets) {
    p.feed(frame.span(), [&](const auto& m) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, xsens::XsensReply>) {
        offsets.push_back(m.stream_offset);
      }
    });
  };
  xsens::XsensParser without;
  without.feed(part, [](const auto&) {});
  std::vector<std::uint64_t> none;
  replies(without, none);
  EXPECT_TRUE(none.empty()) << "without reset the part frame swallows the next one";

  xsens::XsensParser p;
  p.feed(part, [](const auto&) {});
  p.reset();
  std::vector<std::uint64_t> offsets;
  replies(p, offsets);
  ASSERT_EQ(offsets.size(), 1U);
  EXPECT_EQ(offsets[0], 0U);
  EXPECT_EQ(p.counters().bytes, part.size() + frame.size);
  EXPECT_EQ(p.counters().discarded_bytes, part.size()) << "the dropped part is counted";
}

TEST(ParserReset, LowLevelDropsThePartLine) {
  const auto run = [](bool reset) {
    lowlevel::Parser p;
    p.feed(bytes("ER"), [](const auto&) {});
    if (reset) p.reset();
    int reports = 0, errors = 0;
    p.feed(bytes("ER3\n"), [&](const auto& m) {
      using M = std::decay_t<decltype(m)>;
      if constexpr (std::is_same_v<M, lowlevel::ErrorReport>) ++reports;
      if constexpr (std::is_same_v<M, ParseError>) ++errors;
    });
    return std::pair{reports, errors};
  };
  EXPECT_EQ(run(false), (std::pair{0, 1})) << "without reset 'ERER3' is malformed";
  EXPECT_EQ(run(true), (std::pair{1, 0}));
}

TEST(ParserReset, GpsEpochAssemblerForgetsTheHalfEpoch) {
  nmea::Gga gga{};
  gga.has_time = true;
  gga.time_of_day_ns = 1'000'000'000;
  nmea::Rmc rmc{};
  rmc.has_time = true;
  rmc.time_of_day_ns = gga.time_of_day_ns;
  nmea::GpsEpochAssembler without;
  (void)without.on_gga(gga);
  EXPECT_TRUE(without.on_rmc(rmc).has_value());
  nmea::GpsEpochAssembler a;
  (void)a.on_gga(gga);
  a.reset();
  EXPECT_FALSE(a.on_rmc(rmc).has_value()) << "the GGA before the reset is forgotten";
  EXPECT_TRUE(a.on_gga(gga).has_value());
}

}  // namespace
}  // namespace fsae::drivers
