// Command builders (byte-exact, hand-computed) and the [drivers.ibeo] parameters and geometry.
#include "drivers/ibeo/ibeo_commands.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "drivers/ibeo/ibeo_params.hpp"
#include "drivers/ibeo/ibeo_parser.hpp"
#include "ibeo_test_frames.hpp"

namespace fsae::drivers::ibeo {
namespace {

using test::Bytes;

Bytes bytes_of(const IbeoCommandFrame& f) {
  return {f.view().begin(), f.view().end()};
}

// The header every command below shares: magic, previous size 0, payload size, reserved 0,
// device 0, type 20 10, NTP 2024-01-01 + 0.5 s = E9 3C 7F 00 | 80 00 00 00.
Bytes header(unsigned payload_size) {
  return {0xAF, 0xFE, 0xC0, 0xC2, 0,    0,
          0,    0,    0,    0,    0,    static_cast<std::uint8_t>(payload_size),
          0,    0,    0x20, 0x10, 0xE9, 0x3C,
          0x7F, 0x00, 0x80, 0,    0,    0};
}

constexpr std::int64_t kNow = test::kUnix2024Ns + 500000000;

TEST(IbeoCommands, StartStopAndStatusAreFourBytePayloads) {
  Bytes start = header(4);
  test::append(start, {0x20, 0x00, 0x00, 0x00});
  EXPECT_EQ(bytes_of(make_start_measure(kNow)), start);
  Bytes stop = header(4);
  test::append(stop, {0x21, 0x00, 0x00, 0x00});
  EXPECT_EQ(bytes_of(make_stop_measure(kNow)), stop);
  Bytes status = header(4);
  test::append(status, {0x01, 0x00, 0x00, 0x00});
  EXPECT_EQ(bytes_of(make_get_status(kNow)), status);
}

TEST(IbeoCommands, GetAndSetParameter) {
  Bytes get = header(6);
  test::append(get, {0x11, 0x00, 0x00, 0x00, 0x02, 0x11});  // index 0x1102 LE
  EXPECT_EQ(bytes_of(make_get_parameter(0x1102, kNow)), get);
  Bytes set = header(10);
  test::append(set, {0x10, 0x00, 0x00, 0x00, 0x00, 0x12, 0x78, 0x56, 0x34, 0x12});
  EXPECT_EQ(bytes_of(make_set_parameter(0x1200, 0x12345678U, kNow)), set);
}

TEST(IbeoCommands, ScanFrequencyIsIn256thsOfAHertz) {
  // 12.5 x 256 = 3200 = 0x0C80, 25 x 256 = 6400 = 0x1900, 50 x 256 = 12800 = 0x3200.
  const std::pair<ScanFrequency, Bytes> cases[] = {
      {ScanFrequency::hz_12_5, {0x80, 0x0C, 0x00, 0x00}},
      {ScanFrequency::hz_25, {0x00, 0x19, 0x00, 0x00}},
      {ScanFrequency::hz_50, {0x00, 0x32, 0x00, 0x00}},
  };
  for (const auto& [frequency, value] : cases) {
    Bytes expected = header(10);
    test::append(expected, {0x10, 0x00, 0x00, 0x00, 0x02, 0x11});
    test::append(expected, value);
    EXPECT_EQ(bytes_of(make_set_scan_frequency(frequency, kNow)), expected);
  }
}

TEST(IbeoCommands, DeviceIdGoesInHeaderByte13AndFramesParse) {
  const IbeoCommandFrame f = make_get_parameter(0x1105, kNow, 5);
  EXPECT_EQ(f.view()[13], 5);
  // The parser frames commands (a capture of both directions) and counts them as unknown.
  IbeoParser parser;
  int messages = 0;
  parser.feed(f.view(), [&](const auto&) { ++messages; });
  EXPECT_EQ(messages, 0);
  EXPECT_EQ(parser.counters().unknown, 1U);
  EXPECT_EQ(parser.counters().discarded_bytes, 0U);
}

TEST(IbeoParams, DefaultsAreTheSickConvention) {
  const IbeoParams p = ibeo_section().defaults();
  EXPECT_EQ(ibeo_section().table(), "drivers.ibeo");
  EXPECT_DOUBLE_EQ(p.layer0_elevation_deg, -1.2);
  EXPECT_DOUBLE_EQ(p.layer1_elevation_deg, -0.4);
  EXPECT_DOUBLE_EQ(p.layer2_elevation_deg, 0.4);
  EXPECT_DOUBLE_EQ(p.layer3_elevation_deg, 1.2);
  EXPECT_EQ(p.port, 12002);
  EXPECT_EQ(p.max_payload_bytes, 262144);
  EXPECT_DOUBLE_EQ(p.scan_frequency_hz, 12.5);
  EXPECT_DOUBLE_EQ(p.reply_timeout_s, 0.5);
  EXPECT_EQ(p.attempts, 3);
  EXPECT_NO_THROW(check_ibeo_params(p));
}

TEST(IbeoParams, ScanFrequencyInRangeButNotOneTheLuxTakesIsRejectedByName) {
  IbeoParams p = ibeo_section().defaults();
  for (const double ok : {12.5, 25.0, 50.0}) {
    p.scan_frequency_hz = ok;
    EXPECT_NO_THROW(check_ibeo_params(p)) << ok;
  }
  p.scan_frequency_hz = 30;
  try {
    check_ibeo_params(p);
    ADD_FAILURE() << "30 Hz accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drivers.ibeo.scan_frequency_hz"), std::string::npos)
        << e.what();
  }
  config::Loader loader;
  loader.bind(ibeo_section(), p);
  EXPECT_THROW(loader.load_string("[drivers.ibeo]\nscan_frequency_hz = 100.0\n", "t.toml"),
               config::ConfigError);
}

TEST(IbeoParams, LoadsAndRejectsOutOfRange) {
  IbeoParams p;
  config::Loader loader;
  loader.bind(ibeo_section(), p);
  loader.load_string("[drivers.ibeo]\nlayer0_elevation_deg = -2.9\nmax_payload_bytes = 1048576\n",
                     "test.toml");
  EXPECT_DOUBLE_EQ(p.layer0_elevation_deg, -2.9);
  EXPECT_EQ(p.max_payload_bytes, 1048576);
  EXPECT_THROW(loader.load_string("[drivers.ibeo]\nmax_payload_bytes = 1048577\n", "t.toml"),
               config::ConfigError);
  EXPECT_THROW(loader.load_string("[drivers.ibeo]\nlayer3_elevation_deg = 10.01\n", "t.toml"),
               config::ConfigError);
  EXPECT_THROW(loader.load_string("[drivers.ibeo]\nmax_payload_bytes = 1023\n", "t.toml"),
               config::ConfigError);
}

TEST(IbeoGeometry, PointToLidarXyz) {
  const LayerTable table = make_layer_table(ibeo_section().defaults());
  IbeoScanPoint pt;
  pt.range_m = 10.0F;
  pt.angle_rad = static_cast<float>(std::numbers::pi / 2);  // straight left
  pt.layer = 0;                                             // −1.2°
  LidarPoint xyz;
  ASSERT_TRUE(to_lidar_xyz(pt, table, xyz));
  const double v = -1.2 * std::numbers::pi / 180.0;
  EXPECT_NEAR(xyz.x_m, 0.0, 1e-5);
  EXPECT_NEAR(xyz.y_m, 10.0 * std::cos(v), 1e-5);
  EXPECT_NEAR(xyz.z_m, 10.0 * std::sin(v), 1e-5);  // −0.2094 m: layer 0 looks down
  pt.layer = 3;
  pt.angle_rad = 0.0F;
  ASSERT_TRUE(to_lidar_xyz(pt, table, xyz));
  EXPECT_NEAR(xyz.x_m, 10.0 * std::cos(-v), 1e-5);
  EXPECT_NEAR(xyz.y_m, 0.0, 1e-6);
  EXPECT_NEAR(xyz.z_m, 0.20943, 1e-4);
  pt.layer = 4;
  EXPECT_FALSE(to_lidar_xyz(pt, table, xyz));
}

}  // namespace
}  // namespace fsae::drivers::ibeo
