// Payload decoders and NTP conversions, called directly with hand-built payloads.
#include "drivers/ibeo/ibeo_payload.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "drivers/ibeo/ibeo_wire.hpp"
#include "ibeo_test_frames.hpp"

namespace fsae::drivers::ibeo {
namespace {

using test::Bytes;
constexpr double kPi = std::numbers::pi;

TEST(IbeoNtp, ConvertsSecondsAndFraction) {
  const std::uint64_t sec = test::kNtp2024;
  EXPECT_EQ(ntp64_to_unix_ns(sec << 32), test::kUnix2024Ns);
  EXPECT_EQ(ntp64_to_unix_ns((sec << 32) | 0x80000000U), test::kUnix2024Ns + 500000000);
  EXPECT_EQ(ntp64_to_unix_ns((sec << 32) | 0x40000000U), test::kUnix2024Ns + 250000000);
  // 1 unit = 0.23 ns (truncates to 0); 2^32 − 1 units = 999,999,999.77 ns.
  EXPECT_EQ(ntp64_to_unix_ns((sec << 32) | 1U), test::kUnix2024Ns);
  EXPECT_EQ(ntp64_to_unix_ns((sec << 32) | 0xFFFFFFFFU), test::kUnix2024Ns + 999999999);
  // 5 units = 1.16 ns.
  EXPECT_EQ(ntp64_to_unix_ns((sec << 32) | 5U), test::kUnix2024Ns + 1);
  // The Unix epoch is NTP second 2208988800.
  EXPECT_EQ(ntp64_to_unix_ns(2208988800ULL << 32), 0);
  EXPECT_EQ(ntp64_to_unix_ns(0), -2208988800LL * 1000000000LL);
}

TEST(IbeoNtp, RoundTripsUnixNanoseconds) {
  for (std::int64_t ns : {std::int64_t{0}, std::int64_t{1}, std::int64_t{999999999},
                          test::kUnix2024Ns + 123456789, test::kUnix2024Ns - 1}) {
    EXPECT_EQ(ntp64_to_unix_ns(unix_ns_to_ntp64(ns)), ns) << ns;
  }
  EXPECT_EQ(unix_ns_to_ntp64(test::kUnix2024Ns + 500000000),
            (std::uint64_t{test::kNtp2024} << 32) | 0x80000000U);
}

TEST(IbeoNtp, PayloadTimeIsFractionFirstOnTheWire) {
  // Bytes 6-13 of the scan header: 00 00 00 40 | 00 7F 3C E9 = fraction 0x40000000 LE, then
  // seconds 0xE93C7F00 LE. Swapped halves would read as 1934.
  const Bytes b = {0x00, 0x00, 0x00, 0x40, 0x00, 0x7F, 0x3C, 0xE9};
  EXPECT_EQ(ntp64_to_unix_ns(le64(b.data())), test::kUnix2024Ns + 250000000);
}

TEST(IbeoScanPayload, AnglesUseTheScansTicksPerRotation) {
  test::TestScan s = test::small_scan();
  s.ticks_per_rotation = 5760;  // 16 ticks per degree
  s.points = {{0, 0, 0, 1440, 100, 0, 0}, {0, 0, 0, 2880, 100, 0, 0},  {0, 0, 0, -2880, 100, 0, 0},
              {0, 0, 0, 2881, 100, 0, 0}, {0, 0, 0, -5760, 100, 0, 0}, {0, 0, 0, 6000, 100, 0, 0}};
  const Bytes p = test::scan_payload(s);
  auto out = std::make_unique<IbeoScan>();
  ASSERT_EQ(decode_scan({}, p, *out), nullptr);
  EXPECT_NEAR(out->points[0].angle_rad, kPi / 2, 1e-6);  // 90°
  EXPECT_NEAR(out->points[1].angle_rad, kPi, 1e-6);      // +180° stays +π
  EXPECT_NEAR(out->points[2].angle_rad, kPi, 1e-6);      // −180° becomes +π: (−π, π]
  EXPECT_NEAR(out->points[3].angle_rad, -kPi + 2 * kPi / 5760, 1e-5);  // just past +180°
  EXPECT_NEAR(out->points[4].angle_rad, 0.0, 1e-6);                    // −360°
  EXPECT_NEAR(out->points[5].angle_rad, 240 * 2 * kPi / 5760, 1e-6);   // 375° → 15°
  for (std::uint32_t i = 0; i < out->point_count; ++i) {
    EXPECT_GT(out->points[i].angle_rad, -static_cast<float>(kPi));
    EXPECT_LE(out->points[i].angle_rad, static_cast<float>(kPi));
  }
}

TEST(IbeoScanPayload, RejectsSizeMismatchZeroTicksAndBackwardsTime) {
  auto out = std::make_unique<IbeoScan>();
  test::TestScan s = test::small_scan();
  Bytes p = test::scan_payload(s);
  EXPECT_STREQ(decode_scan({}, std::span(p).first(43), *out),
               "scan shorter than its 44-byte header");
  p.push_back(0);
  EXPECT_STREQ(decode_scan({}, p, *out), "scan size is not 44 + 10 x point count");
  p.pop_back();
  p.pop_back();
  EXPECT_STREQ(decode_scan({}, p, *out), "scan size is not 44 + 10 x point count");
  s.ticks_per_rotation = 0;
  EXPECT_STREQ(decode_scan({}, test::scan_payload(s), *out), "scan ticks per rotation is 0");
  s = test::small_scan();
  s.end_fraction = s.start_fraction - 1;
  EXPECT_STREQ(decode_scan({}, test::scan_payload(s), *out), "scan ends before it starts");
  s.end_fraction = s.start_fraction;  // equal times are accepted
  EXPECT_EQ(decode_scan({}, test::scan_payload(s), *out), nullptr);
}

TEST(IbeoScanPayload, MorePointsThanCapacityAreCountedAsDropped) {
  test::TestScan s = test::small_scan();
  s.points.assign(kScanPointCapacity + 5, test::TestPoint{2, 0, 0, 100, 500, 0, 0});
  s.points.back().distance_cm = 777;
  const Bytes p = test::scan_payload(s);
  auto out = std::make_unique<IbeoScan>();
  ASSERT_EQ(decode_scan({}, p, *out), nullptr);
  EXPECT_EQ(out->point_count, kScanPointCapacity);
  EXPECT_EQ(out->points_dropped, 5U);
  EXPECT_TRUE(out->truncated());
  EXPECT_EQ(out->points[kScanPointCapacity - 1].layer, 2);
  // The exact capacity is not truncated.
  s.points.resize(kScanPointCapacity);
  ASSERT_EQ(decode_scan({}, test::scan_payload(s), *out), nullptr);
  EXPECT_FALSE(out->truncated());
}

TEST(IbeoObjectPayload, DecodesFieldsAndContourFFFFMeansOne) {
  const Bytes p = test::object_list_payload(
      {test::object_bytes(1, 0xFFFF, 1), test::object_bytes(2, 3, 3), test::object_bytes(3, 0, 0)});
  auto out = std::make_unique<IbeoObjectList>();
  ASSERT_EQ(decode_objects({}, p, *out), nullptr);
  EXPECT_EQ(out->scan_start_time_unix_ns, test::kUnix2024Ns + 250000000);
  ASSERT_EQ(out->object_count, 3U);
  const IbeoObject& o = out->objects[0];
  EXPECT_EQ(o.id, 1);
  EXPECT_EQ(o.contour_count, 1);
  EXPECT_FLOAT_EQ(o.contour[0].x_m, 10.0F);
  EXPECT_EQ(o.age_scans, 12);
  EXPECT_EQ(o.relative_time_ms, 5);
  EXPECT_FLOAT_EQ(o.reference_x_m, 12.34F);
  EXPECT_FLOAT_EQ(o.reference_y_m, -2.5F);
  EXPECT_FLOAT_EQ(o.bbox_width_m, 1.8F);
  EXPECT_FLOAT_EQ(o.bbox_length_m, 4.5F);
  EXPECT_FLOAT_EQ(o.box_length_m, 4.4F);
  EXPECT_FLOAT_EQ(o.box_width_m, 1.7F);
  EXPECT_NEAR(o.box_orientation_rad, kPi / 2, 1e-6);  // 9000 x 1/100°
  EXPECT_TRUE(o.absolute_velocity_invalid);
  EXPECT_FLOAT_EQ(o.relative_velocity_x_mps, -1.5F);
  EXPECT_EQ(o.classification, static_cast<std::uint16_t>(IbeoObjectClass::car));
  EXPECT_EQ(o.classification_certainty_pct, 80);
  EXPECT_EQ(out->objects[1].contour_count, 3);
  EXPECT_FLOAT_EQ(out->objects[1].contour[2].x_m, 10.02F);
  EXPECT_FLOAT_EQ(out->objects[1].contour[2].y_m, -0.02F);
  EXPECT_EQ(out->objects[2].contour_count, 0);
}

TEST(IbeoObjectPayload, ContourLimitIs34) {
  auto out = std::make_unique<IbeoObjectList>();
  EXPECT_EQ(decode_objects({}, test::object_list_payload({test::object_bytes(1, 34, 34)}), *out),
            nullptr);
  EXPECT_STREQ(decode_objects({}, test::object_list_payload({test::object_bytes(1, 35, 35)}), *out),
               "object has more than 34 contour points");
}

TEST(IbeoObjectPayload, RejectsOverrunsAndTrailingBytes) {
  auto out = std::make_unique<IbeoObjectList>();
  Bytes p = test::object_list_payload({test::object_bytes(1, 2, 2)});
  EXPECT_STREQ(decode_objects({}, std::span(p).first(p.size() - 1), *out),
               "object contour runs past the end of the payload");
  EXPECT_STREQ(decode_objects({}, std::span(p).first(10 + 57), *out),
               "object runs past the end of the payload");
  EXPECT_STREQ(decode_objects({}, std::span(p).first(9), *out),
               "object list shorter than its header");
  p.push_back(0);
  EXPECT_STREQ(decode_objects({}, p, *out), "object list has bytes after its last object");
  // Two objects declared, one present.
  Bytes two = test::object_list_payload({test::object_bytes(1, 0, 0)});
  two[8] = 2;
  EXPECT_STREQ(decode_objects({}, two, *out), "object runs past the end of the payload");
}

TEST(IbeoObjectPayload, ObjectsBeyondCapacityAreValidatedAndCounted) {
  std::vector<Bytes> objects(kObjectCapacity + 2, test::object_bytes(1, 1, 1));
  auto out = std::make_unique<IbeoObjectList>();
  ASSERT_EQ(decode_objects({}, test::object_list_payload(objects), *out), nullptr);
  EXPECT_EQ(out->object_count, kObjectCapacity);
  EXPECT_EQ(out->objects_dropped, 2U);
  objects.back() = test::object_bytes(1, 40, 40);  // invalid even though it is not stored
  EXPECT_NE(decode_objects({}, test::object_list_payload(objects), *out), nullptr);
}

TEST(IbeoErrorPayload, DecodesEveryNamedBit) {
  IbeoErrorWarning e;
  ASSERT_EQ(decode_error_warning({}, test::error_payload(0, 0, 0, 0), e), nullptr);
  EXPECT_FALSE(e.any_error());
  EXPECT_FALSE(e.motor_fault || e.sensor_defect || e.bad_command);
  ASSERT_EQ(decode_error_warning({},
                                 test::error_payload(0x0004 | 0x0100 | 0x0800, 0x0001 | 0x0040,
                                                     0x0008 | 0x0080, 0x0002 | 0x0020),
                                 e),
            nullptr);
  EXPECT_TRUE(e.any_error());
  EXPECT_TRUE(e.scan_buffer_incomplete);
  EXPECT_FALSE(e.scan_buffer_overflow);
  EXPECT_TRUE(e.apd_under_temperature);
  EXPECT_FALSE(e.apd_over_temperature);
  EXPECT_FALSE(e.sensor_defect);
  EXPECT_TRUE(e.motor_fault);
  EXPECT_TRUE(e.no_scan_data);
  EXPECT_TRUE(e.processing_timeout);
  EXPECT_FALSE(e.config_data_bad);
  EXPECT_TRUE(e.low_temperature);
  EXPECT_TRUE(e.sync_problem);
  EXPECT_FALSE(e.high_temperature);
  EXPECT_TRUE(e.ethernet_blocked);
  EXPECT_TRUE(e.bad_command);
  EXPECT_FALSE(e.can_blocked);
  ASSERT_EQ(decode_error_warning({}, test::error_payload(0x0002, 0x0230, 0x0011, 0x0055), e),
            nullptr);
  EXPECT_TRUE(e.motor_fault);
  EXPECT_TRUE(e.config_data_bad && e.parameters_bad && e.flexres_parameter_error);
  EXPECT_TRUE(e.internal_comms_warning && e.high_temperature);
  EXPECT_TRUE(e.can_blocked && e.bad_can_message && e.check_ethernet_data &&
              e.memory_access_failure);
  EXPECT_STREQ(decode_error_warning({}, Bytes(15, 0), e), "error/warning payload is not 16 bytes");
}

TEST(IbeoReplyPayload, EchoErrorBitParameterAndStatus) {
  IbeoCommandReply r;
  Bytes ok = {0x20, 0x00};  // StartMeasure succeeded
  ASSERT_EQ(decode_command_reply({}, ok, r), nullptr);
  EXPECT_EQ(r.command_id, 0x0020);
  EXPECT_FALSE(r.failed);
  Bytes failed = {0x10, 0x80};  // SetParameter failed: 0x8010
  ASSERT_EQ(decode_command_reply({}, failed, r), nullptr);
  EXPECT_EQ(r.command_id, 0x0010);
  EXPECT_TRUE(r.failed);
  Bytes get;
  test::le16(get, 0x0011);
  test::le16(get, 0x1102);
  test::le32(get, 12800);  // 50 Hz
  ASSERT_EQ(decode_command_reply({}, get, r), nullptr);
  EXPECT_TRUE(r.has_parameter);
  EXPECT_EQ(r.parameter_index, 0x1102);
  EXPECT_EQ(r.parameter_value, 12800U);
  EXPECT_STREQ(decode_command_reply({}, std::span(get).first(7), r),
               "GetParameter reply shorter than 8 bytes");
  Bytes status(32, 0);
  status[0] = 0x01;
  status[2] = 0x34;
  status[3] = 0x12;  // firmware 0x1234
  status[12] = 0x43;
  status[13] = 0x02;  // raw temperature 579 → −(579 − 579.2364) / 3.63 = 0.0651 °C
  ASSERT_EQ(decode_command_reply({}, status, r), nullptr);
  EXPECT_TRUE(r.has_status);
  EXPECT_EQ(r.firmware_version, 0x1234);
  EXPECT_NEAR(r.temperature_degc, 0.0651, 1e-3);
  EXPECT_STREQ(decode_command_reply({}, Bytes(1, 0), r), "command reply shorter than 2 bytes");
}

}  // namespace
}  // namespace fsae::drivers::ibeo
