// make_ibeo_decoder(): JSON for messages and errors.
#include <gtest/gtest.h>

#include <vector>

#include "drivers/stream_decoder.hpp"
#include "ibeo_test_frames.hpp"

namespace fsae::drivers {
namespace {

using ibeo::test::Bytes;

TEST(IbeoDecoder, EmitsScanErrorAndParseErrorJson) {
  auto decoder = make_ibeo_decoder();
  Bytes s = ibeo::test::frame(0x2202, ibeo::test::scan_payload(ibeo::test::small_scan(42)));
  Bytes bad = ibeo::test::frame(0x2030, Bytes(15, 0));
  const std::size_t bad_offset = s.size();
  ibeo::test::append(s, bad);
  ibeo::test::append(s, ibeo::test::frame(0x2030, ibeo::test::error_payload(0x0008, 0, 0, 0)));
  std::vector<nlohmann::ordered_json> out;
  decoder->feed(s, [&](const nlohmann::ordered_json& j) { out.push_back(j); });
  ASSERT_EQ(out.size(), 3U);
  EXPECT_EQ(out[0]["type"], "scan");
  EXPECT_EQ(out[0]["scan_number"], 42);
  EXPECT_EQ(out[0]["point_count"], 3);
  EXPECT_EQ(out[0]["start_time_unix_ns"], ibeo::test::kUnix2024Ns + 250000000);
  ASSERT_EQ(out[0]["points"].size(), 3U);
  EXPECT_EQ(out[0]["point_fields"][4], "range_m");
  EXPECT_EQ(out[0]["points"][1][1], 2);  // echo
  EXPECT_DOUBLE_EQ(out[0]["points"][1][4].get<double>(), 25.5);
  EXPECT_DOUBLE_EQ(out[0]["points"][0][3].get<double>(), 0.17453);  // 10° to 1e-5 rad
  // Rounded to the wire's resolution, so the text is short: 50° prints as 0.87266.
  EXPECT_EQ(out[0]["start_angle_rad"].dump(), "0.87266");
  EXPECT_EQ(out[1]["type"], "error");
  EXPECT_EQ(out[1]["reason"], "error/warning payload is not 16 bytes");
  EXPECT_EQ(out[1]["offset"], bad_offset);
  EXPECT_EQ(out[2]["type"], "error_warning");
  EXPECT_EQ(out[2]["raised"], nlohmann::ordered_json::array({"scan_buffer_overflow"}));
  EXPECT_EQ(decoder->counters().frames, 2U);
  EXPECT_EQ(decoder->counters().malformed, 1U);
}

}  // namespace
}  // namespace fsae::drivers
