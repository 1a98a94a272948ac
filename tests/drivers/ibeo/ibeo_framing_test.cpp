// Framing: header fields and byte order, split feeding, resync after garbage and bad frames,
// truncated and oversized frames, interleaved types, counters.
#include <gtest/gtest.h>

#include <numbers>

#include "ibeo_collector.hpp"
#include "ibeo_test_frames.hpp"

namespace fsae::drivers::ibeo {
namespace {

using test::Bytes;
using test::Collector;

Bytes scan_frame(unsigned number) {
  return test::frame(0x2202, test::scan_payload(test::small_scan(number)));
}

Bytes mixed_stream() {
  Bytes s;
  test::append(s, scan_frame(1));
  test::append(s, test::frame(0x2221, test::object_list_payload({test::object_bytes(3, 2, 2)})));
  test::append(s, test::frame(0x2030, test::error_payload(0x0008, 0, 0, 0)));
  test::append(s, test::frame(0x2805, Bytes(12, 0x11)));  // vehicle state: not decoded
  Bytes reply;
  test::le16(reply, 0x0011);
  test::le16(reply, 0x1102);
  test::le32(reply, 6400);
  test::append(s, test::frame(0x2020, reply));
  test::append(s, scan_frame(2));
  return s;
}

const std::vector<std::string> kMixedEvents = {"scan 1", "objects 1", "errors", "reply 17",
                                               "scan 2"};

TEST(IbeoFraming, DecodesHeaderAndScanFields) {
  IbeoParser parser;
  Collector c;
  const Bytes f = scan_frame(42);
  parser.feed(f, c);
  ASSERT_EQ(c.events, std::vector<std::string>{"scan 42"});
  const IbeoScan& s = *c.last_scan;
  EXPECT_EQ(s.header.stream_offset, 0U);
  EXPECT_EQ(s.header.device_id, 7);
  EXPECT_EQ(s.header.data_type, 0x2202);
  EXPECT_EQ(s.header.payload_size_bytes, 44U + 3U * 10U);
  // Header NTP (big-endian): 2024-01-01 + 0x80000000 / 2^32 s = + 0.5 s.
  EXPECT_EQ(s.header.sent_time_unix_ns, test::kUnix2024Ns + 500000000LL);
  // Payload NTP (little-endian u64, fraction first): start + 0.25 s, end + 0.5 s.
  EXPECT_EQ(s.start_time_unix_ns, test::kUnix2024Ns + 250000000LL);
  EXPECT_EQ(s.end_time_unix_ns, test::kUnix2024Ns + 500000000LL);
  EXPECT_EQ(s.scan_number, 42);
  EXPECT_EQ(s.scanner_status, 0x0003);
  EXPECT_DOUBLE_EQ(s.sync_phase_offset_ns, 4096.0);  // 10 x 409.6 ns
  EXPECT_EQ(s.ticks_per_rotation, 11520);
  EXPECT_NEAR(s.start_angle_rad, 50.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_NEAR(s.end_angle_rad, -60.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_FLOAT_EQ(s.mount_x_m, 1.5F);
  EXPECT_FLOAT_EQ(s.mount_y_m, -0.2F);
  EXPECT_FLOAT_EQ(s.mount_z_m, 0.5F);
  ASSERT_EQ(s.point_count, 3U);
  EXPECT_FALSE(s.truncated());
  EXPECT_EQ(s.points[0].layer, 0);
  EXPECT_EQ(s.points[0].echo, 0);
  EXPECT_NEAR(s.points[0].angle_rad, 10.0 * std::numbers::pi / 180.0, 1e-6);  // 320 / 32 = 10°
  EXPECT_FLOAT_EQ(s.points[0].range_m, 10.0F);
  EXPECT_FLOAT_EQ(s.points[0].echo_pulse_width_m, 0.5F);
  EXPECT_EQ(s.points[1].layer, 1);
  EXPECT_EQ(s.points[1].echo, 2);  // the original code's unmasked nibble would have lost this
  EXPECT_EQ(s.points[1].flags, 0x04);
  EXPECT_NEAR(s.points[1].angle_rad, -20.0 * std::numbers::pi / 180.0, 1e-6);
  EXPECT_FLOAT_EQ(s.points[1].range_m, 25.5F);
  EXPECT_EQ(s.points[1].segment_id, 9);
  EXPECT_EQ(s.points[2].layer, 3);
  EXPECT_EQ(s.points[2].echo, 1);
  EXPECT_FLOAT_EQ(s.points[2].range_m, 0.01F);
  EXPECT_EQ(parser.counters().frames, 1U);
  EXPECT_EQ(parser.counters().bytes, f.size());
  EXPECT_EQ(parser.counters().resyncs, 0U);
}

TEST(IbeoFraming, HeaderIsBigEndianByHandComputedBytes) {
  // An error/warning frame written out byte by byte: size 16 = 00 00 00 10, type 20 30,
  // NTP seconds 0xE93C7F00 = 3913056000, fraction 0x00000000.
  const Bytes f = {0xAF, 0xFE, 0xC0, 0xC2, 0, 0, 0, 0, 0, 0, 0, 0x10, 0, 0x02, 0x20, 0x30, 0xE9,
                   0x3C, 0x7F, 0x00, 0, 0, 0, 0,
                   // errReg1 = 0x0300 (LE 00 03): both APD temperature bits
                   0x00, 0x03, 0, 0, 0x10, 0x00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  IbeoParser parser;
  Collector c;
  parser.feed(f, c);
  ASSERT_EQ(c.events, std::vector<std::string>{"errors"});
  EXPECT_EQ(c.last_errors.header.device_id, 2);
  EXPECT_EQ(c.last_errors.header.sent_time_unix_ns, test::kUnix2024Ns);
  EXPECT_TRUE(c.last_errors.sensor_defect);
  EXPECT_TRUE(c.last_errors.high_temperature);
}

TEST(IbeoFraming, SplitAnywhereGivesTheSameMessages) {
  const Bytes s = mixed_stream();
  for (std::size_t cut = 0; cut <= s.size(); ++cut) {
    IbeoParser parser;
    Collector c;
    parser.feed(std::span(s).first(cut), c);
    parser.feed(std::span(s).subspan(cut), c);
    ASSERT_EQ(c.events, kMixedEvents) << "cut at " << cut;
    EXPECT_EQ(parser.counters().unknown, 1U);
  }
  IbeoParser parser;
  Collector c;
  for (std::uint8_t byte : s) parser.feed(std::span(&byte, 1), c);
  EXPECT_EQ(c.events, kMixedEvents);
  EXPECT_EQ(parser.counters().frames, 5U);
  EXPECT_EQ(parser.counters().bytes, s.size());
  EXPECT_EQ(parser.pending_bytes(), 0U);
}

TEST(IbeoFraming, ResyncsAfterGarbageAndCountsDiscardedBytes) {
  // Garbage that holds partial magic words (AF, AF FE C0) but no full one.
  const Bytes garbage = {0x00, 0xAF, 0x12, 0xAF, 0xFE, 0xC0, 0x00, 0xC2, 0xAF};
  Bytes s = garbage;
  test::append(s, scan_frame(1));
  test::append(s, garbage);
  test::append(s, scan_frame(2));
  IbeoParser parser;
  Collector c;
  parser.feed(s, c);
  EXPECT_EQ(c.events, (std::vector<std::string>{"scan 1", "scan 2"}));
  EXPECT_EQ(parser.counters().resyncs, 2U);
  EXPECT_EQ(parser.counters().discarded_bytes, 2 * garbage.size());
  EXPECT_EQ(c.last_scan->header.stream_offset, 2 * garbage.size() + scan_frame(1).size());
}

TEST(IbeoFraming, ResyncsAfterCorruptedHeaderSize) {
  Bytes bad = scan_frame(1);
  bad[8] = 0x7F;  // payload size now ~2 GB: oversized
  Bytes s = bad;
  test::append(s, scan_frame(2));
  IbeoParser parser;
  Collector c;
  parser.feed(s, c);
  ASSERT_EQ(c.events, (std::vector<std::string>{"error @0", "scan 2"}));
  EXPECT_EQ(c.reasons[0], "oversized frame");
  EXPECT_EQ(parser.counters().oversized, 1U);
  EXPECT_EQ(parser.counters().resyncs, 1U);
  EXPECT_EQ(parser.counters().discarded_bytes, bad.size());
}

TEST(IbeoFraming, ResyncsAfterCorruptedMagic) {
  Bytes bad = scan_frame(1);
  bad[2] = 0x00;
  Bytes s = bad;
  test::append(s, scan_frame(2));
  IbeoParser parser;
  Collector c;
  parser.feed(s, c);
  EXPECT_EQ(c.events, std::vector<std::string>{"scan 2"});
  EXPECT_EQ(parser.counters().discarded_bytes, bad.size());
  EXPECT_EQ(parser.counters().resyncs, 1U);
}

TEST(IbeoFraming, TruncatedFrameDoesNotSwallowTheNextOne) {
  const Bytes whole = scan_frame(1);
  const Bytes cut(whole.begin(), whole.begin() + 40);  // header + 16 payload bytes
  Bytes s = cut;
  test::append(s, scan_frame(2));
  test::append(s, scan_frame(3));
  IbeoParser parser;
  Collector c;
  parser.feed(s, c);
  ASSERT_EQ(c.events, (std::vector<std::string>{"error @0", "scan 2", "scan 3"}));
  EXPECT_EQ(c.reasons[0], "truncated frame: magic word inside the payload");
  EXPECT_EQ(parser.counters().malformed, 1U);
  EXPECT_EQ(parser.counters().discarded_bytes, cut.size());
  EXPECT_EQ(c.last_scan->header.stream_offset, cut.size() + whole.size());
}

TEST(IbeoFraming, OversizedFrameIsSkippedWithoutBufferingIt) {
  // Limit 1024 bytes; a 4000-byte unknown frame (just over, by a lot) and one of exactly 1024.
  IbeoParser parser(1024);
  Collector c;
  const Bytes big = test::frame(0x2805, Bytes(4000, 0x55));
  const Bytes at_limit = test::frame(0x2805, Bytes(1024, 0x55));
  const Bytes over_by_one = test::frame(0x2805, Bytes(1025, 0x55));
  Bytes s = big;
  test::append(s, at_limit);
  test::append(s, over_by_one);
  test::append(s, scan_frame(9));
  for (std::size_t i = 0; i < s.size(); i += 100) {
    parser.feed(std::span(s).subspan(i, std::min<std::size_t>(100, s.size() - i)), c);
    EXPECT_LE(parser.pending_bytes(), 24U + 1024U);
  }
  EXPECT_EQ(c.events,
            (std::vector<std::string>{
                "error @0", "error @" + std::to_string(big.size() + at_limit.size()), "scan 9"}));
  EXPECT_EQ(parser.counters().oversized, 2U);
  EXPECT_EQ(parser.counters().unknown, 1U);
  EXPECT_EQ(parser.counters().discarded_bytes, big.size() + over_by_one.size());
}

TEST(IbeoFraming, MalformedPayloadIsCountedAndTheStreamContinues) {
  test::TestScan bad = test::small_scan(1);
  bad.declared_points = 4;  // 44 + 10 x 4 != 74
  Bytes s = test::frame(0x2202, test::scan_payload(bad));
  test::append(s, test::frame(0x2030, test::error_payload(0, 0, 0, 0)));
  test::append(s, scan_frame(2));
  IbeoParser parser;
  Collector c;
  parser.feed(s, c);
  ASSERT_EQ(c.events, (std::vector<std::string>{"error @0", "errors", "scan 2"}));
  EXPECT_EQ(c.reasons[0], "scan size is not 44 + 10 x point count");
  EXPECT_EQ(parser.counters().malformed, 1U);
  EXPECT_EQ(parser.counters().frames, 2U);
}

TEST(IbeoFraming, ResetDropsThePartialFrame) {
  const Bytes whole = scan_frame(1);
  IbeoParser parser;
  Collector c;
  parser.feed(std::span(whole).first(50), c);
  EXPECT_EQ(parser.pending_bytes(), 50U);
  parser.reset();
  EXPECT_EQ(parser.pending_bytes(), 0U);
  parser.feed(scan_frame(2), c);
  EXPECT_EQ(c.events, std::vector<std::string>{"scan 2"});
  EXPECT_EQ(c.last_scan->header.stream_offset, 50U);  // offsets keep counting across a reset
  EXPECT_EQ(parser.counters().discarded_bytes, 50U);
  EXPECT_EQ(parser.counters().errors(), 0U);
}

TEST(IbeoFraming, CountersAddUp) {
  Bytes s = {1, 2, 3};
  test::append(s, mixed_stream());
  s.push_back(0xAF);  // a partial magic word stays pending
  IbeoParser parser;
  Collector c;
  parser.feed(s, c);
  const auto& k = parser.counters();
  EXPECT_EQ(k.bytes, s.size());
  EXPECT_EQ(k.frames, 5U);
  EXPECT_EQ(k.unknown, 1U);
  EXPECT_EQ(k.discarded_bytes, 3U);
  EXPECT_EQ(parser.pending_bytes(), 1U);
  EXPECT_EQ(k.errors(), 0U);
}

}  // namespace
}  // namespace fsae::drivers::ibeo
