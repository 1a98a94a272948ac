// make_xsens_decoder(): JSON per frame, errors with offsets, counters.
#include "drivers/xsens/xsens_decoder.hpp"

#include <gtest/gtest.h>

#include "tests/drivers/xsens/xsens_test_util.hpp"

namespace fsae::drivers::xsens {
namespace {

using test::Bytes;
using Json = nlohmann::ordered_json;

std::vector<Json> decode_all(StreamDecoder& d, const Bytes& bytes) {
  std::vector<Json> out;
  d.feed(bytes, [&out](const Json& j) { out.push_back(j); });
  return out;
}

TEST(XsensDecoder, EmitsDataRepliesAndErrors) {
  Bytes p2;
  test::packet(p2, 0x1020, {0x00, 0x09});
  Bytes q;
  for (const float v : {1.0F, 0.0F, 0.0F, 0.0F}) test::put_f32(q, v);
  test::packet(p2, 0x2014, q);
  Bytes a;
  for (const float v : {0.0F, 0.5F, -9.75F}) test::put_f32(a, v);
  test::packet(p2, 0x4020, a);
  Bytes legacy;
  for (int i = 0; i < 6; ++i) test::put_f32(legacy, 0.0F);
  for (const float v : {1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.0F, 7.0F, 8.0F, 9.0F})
    test::put_f32(legacy, v);
  test::put16(legacy, 12);
  Bytes bad = test::frame(0x31, {});
  bad.back() ^= 0x10;
  const Bytes m2 = test::frame(0x36, p2);
  const Bytes stream = test::cat({m2, test::frame(0x32, legacy), bad, test::frame(0x42, {33}),
                                  test::frame(0x01, {0, 0x30, 0x12, 0x34}),
                                  test::frame(0xC1, {0x10, 0x20, 0xFF, 0xFF})});
  auto decoder = fsae::drivers::make_xsens_decoder();
  const auto out = decode_all(*decoder, stream);
  ASSERT_EQ(out.size(), 6U);
  EXPECT_EQ(out[0]["type"], "MTData2");
  EXPECT_EQ(out[0]["packet_counter"], 9);
  EXPECT_EQ(out[0]["quaternion"], Json::parse("[1.0, 0.0, 0.0, 0.0]"));
  EXPECT_EQ(out[0]["accel_mps2"], Json::parse("[0.0, 0.5, -9.75]"));
  EXPECT_EQ(out[0]["frame"], "ned");
  EXPECT_FALSE(out[0].contains("gyro_radps"));
  EXPECT_EQ(out[1]["type"], "MTData");
  EXPECT_EQ(out[1]["offset"], m2.size());
  EXPECT_EQ(out[1]["sample_counter"], 12);
  EXPECT_EQ(out[1]["R_LS"], Json::parse("[[1.0,4.0,7.0],[2.0,5.0,8.0],[3.0,6.0,9.0]]"));
  EXPECT_EQ(out[2], Json::parse(R"({"type":"error","reason":"bad checksum","offset":)" +
                                std::to_string(m2.size() + 67) + "}"));
  EXPECT_EQ(out[3]["type"], "Error");
  EXPECT_EQ(out[3]["code"], 33);
  EXPECT_EQ(out[3]["text"], "invalid parameter");
  EXPECT_EQ(out[4]["type"], "DeviceID");
  EXPECT_EQ(out[4]["device_id"], 0x00301234);
  EXPECT_EQ(out[5]["type"], "OutputConfiguration");
  EXPECT_EQ(out[5]["outputs"], Json::parse(R"([{"data_id":4128,"rate_hz":65535}])"));
  EXPECT_EQ(decoder->counters().frames, 5U);
  EXPECT_EQ(decoder->counters().checksum_errors, 1U);
}

TEST(XsensDecoder, ConfiguredLegacyLayout) {
  XsensParserConfig config;
  config.legacy = {0x0004, 0x00000005};  // Euler only, sample counter
  auto decoder = make_xsens_decoder(config);
  Bytes p;
  for (const float v : {1.5F, -2.0F, 90.0F}) test::put_f32(p, v);
  test::put16(p, 3);
  const auto out = decode_all(*decoder, test::frame(0x32, p));
  ASSERT_EQ(out.size(), 1U);
  EXPECT_EQ(out[0]["euler_deg"], Json::parse("[1.5, -2.0, 90.0]"));
  EXPECT_EQ(out[0]["frame"], "nwu");
}

}  // namespace
}  // namespace fsae::drivers::xsens
