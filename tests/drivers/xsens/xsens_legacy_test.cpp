// Legacy MTData (0x32): the original car's 67-byte frame and the other layouts.
#include <gtest/gtest.h>

#include "tests/drivers/xsens/xsens_test_util.hpp"

namespace fsae::drivers::xsens {
namespace {

using test::Bytes;

// The original car's payload: acc, gyr, 9 matrix values, sample counter (protocols.md §2.3).
Bytes original_car_payload(const float (&wire_matrix)[9], std::uint16_t counter) {
  Bytes p;
  for (const float v : {0.5F, -1.25F, -9.75F}) test::put_f32(p, v);  // acc
  for (const float v : {0.125F, -0.25F, 2.0F}) test::put_f32(p, v);  // gyr
  for (const float v : wire_matrix) test::put_f32(p, v);
  test::put16(p, counter);
  return p;
}

XsensData parse_one(XsensParser& parser, const Bytes& frame) {
  const auto events = test::parse_all(parser, frame);
  EXPECT_EQ(events.size(), 1U);
  const auto data = test::only<XsensData>(events);
  if (data.empty()) {
    ADD_FAILURE() << "no data";
    return {};
  }
  return data[0];
}

TEST(XsensLegacy, OriginalCarFrameIs67BytesAndDecodes) {
  const float wire[9] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  const Bytes payload = original_car_payload(wire, 0xBEEF);
  ASSERT_EQ(payload.size(), 62U);  // 12 + 12 + 36 + 2
  const Bytes f = test::frame(0x32, payload);
  ASSERT_EQ(f.size(), 67U);
  EXPECT_EQ((Bytes(f.begin(), f.begin() + 4)), (Bytes{0xFA, 0xFF, 0x32, 0x3E}));

  XsensParser parser;  // defaults to mode 0x0006, settings 0x80000049
  EXPECT_EQ(parser.legacy_layout_in_use().payload_bytes, 62U);
  const XsensData d = parse_one(parser, f);
  EXPECT_EQ(d.source, DataSource::legacy_mtdata);
  EXPECT_EQ(d.frame, CoordinateFrame::ned);  // settings bit 31
  EXPECT_TRUE(d.present.accel && d.present.gyro && d.present.rotation && d.present.sample_counter);
  EXPECT_FALSE(d.present.mag || d.present.euler || d.present.quaternion || d.present.temperature);
  EXPECT_EQ(d.accel_mps2, (std::array<double, 3>{0.5, -1.25, -9.75}));
  EXPECT_EQ(d.gyro_radps, (std::array<double, 3>{0.125, -0.25, 2.0}));
  EXPECT_EQ(d.sample_counter, 0xBEEF);
  // Column-major wire: (1,2,3) is the first column, so row 0 reads 1, 4, 7.
  EXPECT_EQ(d.R_LS, (std::array<double, 9>{1, 4, 7, 2, 5, 8, 3, 6, 9}));
  // Roll and pitch were always zero on the original car because no Euler block is sent.
  EXPECT_EQ(d.euler_deg, (std::array<double, 3>{0, 0, 0}));
}

TEST(XsensLegacy, MatrixRotatesSensorVectorsIntoTheLocalFrame) {
  // Yaw +90 deg about Z: sensor X points along local Y. R_LS = [[0,-1,0],[1,0,0],[0,0,1]],
  // columns (0,1,0), (-1,0,0), (0,0,1) on the wire.
  const float wire[9] = {0, 1, 0, -1, 0, 0, 0, 0, 1};
  XsensParser parser;
  const XsensData d = parse_one(parser, test::frame(0x32, original_car_payload(wire, 1)));
  const std::array<double, 3> v_s{1, 0, 0};
  std::array<double, 3> v_l{};
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) v_l[r] += d.R_LS[3 * r + c] * v_s[c];
  }
  EXPECT_EQ(v_l, (std::array<double, 3>{0, 1, 0}));
}

TEST(XsensLegacy, QuaternionLayoutWithMagIsNwuByDefault) {
  XsensParserConfig config;
  config.legacy = {0x0006, 0x00000001};  // sample counter, quaternion, acc/gyr/mag, NWU
  XsensParser parser(config);
  EXPECT_EQ(parser.legacy_layout_in_use().payload_bytes, 54U);
  Bytes p;
  for (int i = 0; i < 9; ++i) test::put_f32(p, static_cast<float>(i));
  for (const float v : {0.5F, 0.5F, -0.5F, 0.5F}) test::put_f32(p, v);
  test::put16(p, 7);
  const XsensData d = parse_one(parser, test::frame(0x32, p));
  EXPECT_EQ(d.frame, CoordinateFrame::nwu);
  EXPECT_EQ(d.mag_au, (std::array<double, 3>{6, 7, 8}));
  EXPECT_EQ(d.quaternion_LS, (std::array<double, 4>{0.5, 0.5, -0.5, 0.5}));
  EXPECT_TRUE(d.present.mag && d.present.quaternion);
  EXPECT_EQ(d.sample_counter, 7);
}

TEST(XsensLegacy, EulerLayoutWithoutMag) {
  XsensParserConfig config;
  config.legacy = {0x0006, 0x80000045};  // counter, Euler, no mag, NED
  XsensParser parser(config);
  Bytes p;
  for (int i = 0; i < 6; ++i) test::put_f32(p, 1.0F);
  for (const float v : {10.5F, -45.0F, 179.0F}) test::put_f32(p, v);
  test::put16(p, 9);
  ASSERT_EQ(p.size(), 38U);
  const XsensData d = parse_one(parser, test::frame(0x32, p));
  EXPECT_EQ(d.euler_deg, (std::array<double, 3>{10.5, -45.0, 179.0}));
  EXPECT_TRUE(d.present.euler);
  EXPECT_FALSE(d.present.mag);
}

TEST(XsensLegacy, TemperatureAndStatusWhenEnabled) {
  XsensParserConfig config;
  config.legacy = {0x0807, 0x00000000};  // temp, calib, orient, status; quaternion; no counter
  XsensParser parser(config);
  Bytes p;
  test::put_f32(p, 31.5F);
  for (int i = 0; i < 9; ++i) test::put_f32(p, 0.0F);
  for (const float v : {1.0F, 0.0F, 0.0F, 0.0F}) test::put_f32(p, v);
  p.push_back(0x01);
  ASSERT_EQ(p.size(), 57U);
  const XsensData d = parse_one(parser, test::frame(0x32, p));
  EXPECT_EQ(d.temperature_degc, 31.5);
  EXPECT_TRUE(d.present.temperature && d.present.status_byte);
  EXPECT_EQ(d.status_byte, 0x01);
  EXPECT_FALSE(d.present.sample_counter);
}

TEST(XsensLegacy, FixedPointFormats) {
  {  // 12.20, Euler only, with counter: 3 x 4 + 2 bytes.
    XsensParserConfig config;
    config.legacy = {0x0004, 0x00000105};
    XsensParser parser(config);
    Bytes p{0xFF, 0x64, 0x00, 0x00};  // -9.75 * 2^20 = -0x9C0000, worked by hand
    test::put_fixed1220(p, 0.5);
    test::put_fixed1220(p, 179.25);
    test::put16(p, 3);
    const XsensData d = parse_one(parser, test::frame(0x32, p));
    EXPECT_EQ(d.euler_deg, (std::array<double, 3>{-9.75, 0.5, 179.25}));
  }
  {  // 16.32, quaternion only, with counter: 4 x 6 + 2 bytes.
    XsensParserConfig config;
    config.legacy = {0x0004, 0x00000201};
    XsensParser parser(config);
    Bytes p{0x40, 0x00, 0x00, 0x00, 0xFF, 0xF6};  // -9.75 = -10 + 0.25: fraction, integer
    test::put_fixed1632(p, 0.5);
    test::put_fixed1632(p, -0.5);
    test::put_fixed1632(p, 1.0);
    test::put16(p, 3);
    ASSERT_EQ(p.size(), 26U);
    const XsensData d = parse_one(parser, test::frame(0x32, p));
    EXPECT_EQ(d.quaternion_LS, (std::array<double, 4>{-9.75, 0.5, -0.5, 1.0}));
  }
}

TEST(XsensLegacy, LengthMismatchIsMalformed) {
  const float wire[9] = {};
  Bytes p = original_car_payload(wire, 1);
  p.pop_back();
  XsensParser parser;
  const auto events = test::parse_all(parser, test::frame(0x32, p));
  const auto errors = test::only<ParseError>(events);
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_STREQ(errors[0].reason, "MTData length does not match the output mode");
  EXPECT_EQ(parser.counters().malformed, 1U);
  EXPECT_EQ(parser.counters().frames, 0U);
}

TEST(XsensLegacy, UnsupportedLayoutsAreMalformedNotGuessed) {
  XsensParserConfig config;
  config.legacy = {0x4000, 0};  // raw mode
  XsensParser parser(config);
  EXPECT_NE(parser.legacy_layout_in_use().unsupported, nullptr);
  const auto errors = test::only<ParseError>(test::parse_all(parser, test::frame(0x32, {1, 2})));
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_STREQ(errors[0].reason, "raw output mode is not decoded");
  EXPECT_NE(legacy_layout({0x0006, 0x0000000C}).unsupported, nullptr);  // orientation 0b11
  EXPECT_NE(legacy_layout({0x0006, 0x00000300}).unsupported, nullptr);  // format 0b11
}

TEST(XsensLegacy, SkippedBlocksKeepLaterOffsetsRight) {
  // Aux (AIN1 + AIN2), position, velocity, status, counter and UTC, float32: 4 + 12 + 12 + 1 +
  // 2 + 12 bytes after nothing else.
  const LegacyLayout l = legacy_layout({0x0838, 0x00000003});
  EXPECT_EQ(l.payload_bytes, 43U);
  EXPECT_EQ(l.status, 28);
  EXPECT_EQ(l.sample_counter, 29);
  EXPECT_EQ(legacy_layout({0x0008, 0x00000C00}).payload_bytes, 0U);  // both AIN disabled
}

}  // namespace
}  // namespace fsae::drivers::xsens
