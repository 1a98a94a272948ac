// MTData2 (0x36): every decoded data ID, every precision, frame bits, unknown IDs, malformed
// packet lists, interleaved streams and no heap calls per message.
#include <gtest/gtest.h>

#include "rt/alloc_guard.hpp"
#include "tests/drivers/xsens/xsens_test_util.hpp"

namespace fsae::drivers::xsens {
namespace {

using test::Bytes;

Bytes reals(int precision, std::initializer_list<double> values) {
  Bytes b;
  for (const double v : values) test::put_real(b, precision, v);
  return b;
}

XsensData decode(const Bytes& payload) {
  XsensParser parser;
  const auto data = test::only<XsensData>(test::parse_all(parser, test::frame(0x36, payload)));
  if (data.size() != 1) {
    ADD_FAILURE() << "expected one MTData2";
    return {};
  }
  return data[0];
}

TEST(XsensMtData2, RealisticPacketDecodes) {
  Bytes p;
  test::packet(p, 0x1020, {0x01, 0x02});
  test::packet(p, 0x1060, {0x00, 0x01, 0x86, 0xA0});  // 100000 ticks = 10 s at 10 kHz
  test::packet(p, 0x2014, reals(0, {0.5, -0.5, 0.5, -0.5}));
  test::packet(p, 0x4020, reals(0, {0.25, -0.125, -9.75}));
  test::packet(p, 0x4034, reals(0, {0.0, 0.5, -0.25}));
  test::packet(p, 0x8020, reals(0, {0.01171875, 0.0, -1.5}));
  test::packet(p, 0xC020, reals(0, {0.75, 0.0, -0.5}));
  test::packet(p, 0x0810, reals(0, {24.5}));
  test::packet(p, 0xE010, {0x07});
  test::packet(p, 0xE020, {0x00, 0x00, 0x07, 0x03});
  const XsensData d = decode(p);
  EXPECT_EQ(d.source, DataSource::mtdata2);
  EXPECT_EQ(d.packet_counter, 0x0102);
  EXPECT_EQ(d.sample_time_fine, 100000U);
  EXPECT_EQ(d.quaternion_LS, (std::array<double, 4>{0.5, -0.5, 0.5, -0.5}));
  EXPECT_EQ(d.frame, CoordinateFrame::ned);
  EXPECT_EQ(d.accel_mps2, (std::array<double, 3>{0.25, -0.125, -9.75}));
  EXPECT_EQ(d.free_accel_mps2, (std::array<double, 3>{0.0, 0.5, -0.25}));
  EXPECT_EQ(d.gyro_radps, (std::array<double, 3>{0.01171875, 0.0, -1.5}));
  EXPECT_EQ(d.mag_au, (std::array<double, 3>{0.75, 0.0, -0.5}));
  EXPECT_EQ(d.temperature_degc, 24.5);
  EXPECT_EQ(d.status_byte, 0x07);
  EXPECT_EQ(d.status_word, 0x0703U);
  const XsensPresent& s = d.present;
  EXPECT_TRUE(s.packet_counter && s.sample_time_fine && s.quaternion && s.accel && s.free_accel &&
              s.gyro && s.mag && s.temperature && s.status_byte && s.status_word);
  EXPECT_FALSE(s.rotation || s.euler || s.sample_counter);
  EXPECT_EQ(d.unknown_packets, 0);
}

TEST(XsensMtData2, EveryPrecisionGivesTheSameValues) {
  const std::size_t widths[] = {4, 4, 6, 8};
  for (int prec = 0; prec < 4; ++prec) {
    Bytes p;
    test::packet(p, static_cast<std::uint16_t>(0x4020 | prec), reals(prec, {-9.75, 0.5, 1.25}));
    ASSERT_EQ(p.size(), 3 + 3 * widths[prec]);
    const XsensData d = decode(p);
    EXPECT_EQ(d.accel_mps2, (std::array<double, 3>{-9.75, 0.5, 1.25})) << "precision " << prec;
  }
}

TEST(XsensMtData2, FixedPointBytesWorkedByHand) {
  Bytes p;
  // 12.20: -9.75 * 2^20 = -10223616 = 0xFF640000; 1.5 * 2^20 = 0x00180000.
  test::packet(p, 0x8021, {0xFF, 0x64, 0x00, 0x00, 0x00, 0x18, 0x00, 0x00, 0, 0, 0, 0});
  // 16.32: -9.75 = -10 + 0.25: fraction 0x40000000 then integer 0xFFF6; 3.5: 0x80000000, 3.
  test::packet(p, 0x4022, {0x40, 0, 0, 0, 0xFF, 0xF6, 0x80, 0, 0, 0, 0x00, 0x03, 0, 0, 0, 0, 0, 0});
  const XsensData d = decode(p);
  EXPECT_EQ(d.gyro_radps, (std::array<double, 3>{-9.75, 1.5, 0.0}));
  EXPECT_EQ(d.accel_mps2, (std::array<double, 3>{-9.75, 3.5, 0.0}));
}

TEST(XsensMtData2, RotationMatrixIsColumnMajorOnTheWire) {
  for (int prec = 0; prec < 4; ++prec) {
    Bytes p;
    test::packet(p, static_cast<std::uint16_t>(0x2020 | prec),
                 reals(prec, {1, 2, 3, 4, 5, 6, 7, 8, 9}));
    const XsensData d = decode(p);
    // (1,2,3) is the first column: row-major memory reads 1 4 7 / 2 5 8 / 3 6 9.
    EXPECT_EQ(d.R_LS, (std::array<double, 9>{1, 4, 7, 2, 5, 8, 3, 6, 9})) << prec;
    EXPECT_TRUE(d.present.rotation);
  }
  // Yaw +90 deg: columns (0,1,0), (-1,0,0), (0,0,1); sensor X maps to local Y.
  Bytes p;
  test::packet(p, 0x2020, reals(0, {0, 1, 0, -1, 0, 0, 0, 0, 1}));
  const XsensData d = decode(p);
  EXPECT_EQ(d.R_LS[0 * 3 + 0], 0.0);
  EXPECT_EQ(d.R_LS[1 * 3 + 0], 1.0);  // v_L.y = R[1][0] * v_S.x
  EXPECT_EQ(d.R_LS[0 * 3 + 1], -1.0);
}

TEST(XsensMtData2, CoordinateFrameBits) {
  const std::pair<std::uint16_t, CoordinateFrame> cases[] = {{0x2030, CoordinateFrame::enu},
                                                             {0x2034, CoordinateFrame::ned},
                                                             {0x2038, CoordinateFrame::nwu},
                                                             {0x203C, CoordinateFrame::unknown}};
  for (const auto& [id, frame] : cases) {
    Bytes p;
    test::packet(p, id, reals(0, {1.5, -2.5, 90}));
    const XsensData d = decode(p);
    EXPECT_EQ(d.frame, frame) << std::hex << id;
    EXPECT_EQ(d.euler_deg, (std::array<double, 3>{1.5, -2.5, 90}));
  }
}

TEST(XsensMtData2, UnknownIdsAreSkippedBySizeAndCounted) {
  Bytes p;
  test::packet(p, 0x5042, Bytes(16, 0xAA));  // lat/lon, not decoded here
  test::packet(p, 0x1020, {0x00, 0x2A});
  test::packet(p, 0x7010, Bytes(94, 0x55));  // GNSS PVT
  XsensParser parser;
  const auto data = test::only<XsensData>(test::parse_all(parser, test::frame(0x36, p)));
  ASSERT_EQ(data.size(), 1U);
  EXPECT_EQ(data[0].packet_counter, 42);
  EXPECT_EQ(data[0].unknown_packets, 2);
  EXPECT_EQ(parser.unknown_data_ids(), 2U);
  EXPECT_EQ(parser.counters().frames, 1U);
}

TEST(XsensMtData2, MalformedPacketListsAreRejected) {
  const std::pair<Bytes, const char*> cases[] = {
      {{0x10, 0x20, 0x05, 0x00, 0x01}, "MTData2 packet overruns the payload"},
      {{0x10, 0x20}, "MTData2 packet header truncated"},
      {{0x10, 0x20, 0x03, 0x00, 0x01, 0x02}, "MTData2 packet size does not match its data ID"},
      {{0x40, 0x22, 0x0C, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},  // 16.32 needs 18 bytes
       "MTData2 packet size does not match its data ID"}};
  for (const auto& [payload, reason] : cases) {
    XsensParser parser;
    const auto errors = test::only<ParseError>(test::parse_all(parser, test::frame(0x36, payload)));
    ASSERT_EQ(errors.size(), 1U) << reason;
    EXPECT_STREQ(errors[0].reason, reason);
    EXPECT_EQ(parser.counters().malformed, 1U);
  }
}

TEST(XsensMtData2, InterleavedStreamKeepsOrderAndCounts) {
  Bytes p2;
  test::packet(p2, 0x1020, {0x00, 0x05});
  Bytes legacy;
  for (int i = 0; i < 15; ++i) test::put_f32(legacy, 0.0F);
  test::put16(legacy, 77);
  Bytes corrupt = test::frame(0x36, p2);
  corrupt[5] ^= 0x01;  // a flipped data bit: checksum error
  const Bytes unknown_mid = test::frame(0x99, {1, 2, 3});
  const Bytes stream =
      test::cat({test::frame(0x36, p2), Bytes{0x11, 0x22}, test::frame(0x32, legacy), corrupt,
                 test::frame(0x42, {0x04}), unknown_mid, test::frame(0x36, p2)});
  XsensParser parser;
  const auto events = test::parse_all(parser, stream);
  ASSERT_EQ(events.size(), 5U);
  EXPECT_EQ(std::get<XsensData>(events[0]).packet_counter, 5);
  EXPECT_EQ(std::get<XsensData>(events[1]).sample_counter, 77);
  EXPECT_STREQ(std::get<ParseError>(events[2]).reason, "bad checksum");
  EXPECT_EQ(std::get<XsensReply>(events[3]).mid, 0x42);
  EXPECT_EQ(std::get<XsensData>(events[4]).packet_counter, 5);
  const ParserCounters c = parser.counters();
  EXPECT_EQ(c.frames, 4U);
  EXPECT_EQ(c.checksum_errors, 1U);
  EXPECT_EQ(c.unknown, 1U);
  EXPECT_EQ(c.resyncs, 2U);  // the two garbage bytes; the corrupt frame
  EXPECT_EQ(c.discarded_bytes, 2 + corrupt.size());
  EXPECT_EQ(c.bytes, stream.size());
}

TEST(XsensMtData2, NoHeapCallsPerMessageAfterWarmUp) {
  ASSERT_TRUE(rt::alloc_counting_active());
  Bytes p;
  test::packet(p, 0x1020, {0x00, 0x05});
  test::packet(p, 0x2014, reals(0, {1, 0, 0, 0}));
  test::packet(p, 0x4020, reals(0, {0, 0, -9.75}));
  test::packet(p, 0x8020, reals(0, {0, 0, 0}));
  test::packet(p, 0x9999, {1});
  Bytes stream;
  for (int i = 0; i < 50; ++i) {
    const Bytes f = test::frame(0x36, p);
    stream.insert(stream.end(), f.begin(), f.end());
    stream.push_back(0x00);  // garbage between frames: resync path too
    Bytes legacy;            // the original car's 62-byte MTData payload
    for (int k = 0; k < 15; ++k) test::put_f32(legacy, 1.0F);
    test::put16(legacy, static_cast<std::uint16_t>(i));
    const Bytes l = test::frame(0x32, legacy);
    stream.insert(stream.end(), l.begin(), l.end());
  }
  const Bytes bad = test::frame(0x31, {0x01});
  stream.insert(stream.end(), bad.begin(), bad.end() - 1);
  stream.push_back(0x00);
  XsensParser parser;
  std::uint64_t seen = 0;
  auto sink = [&seen](const auto&) { ++seen; };
  parser.feed(stream, sink);  // warm-up
  const rt::HeapCalls before = rt::thread_heap_calls();
  for (int round = 0; round < 100; ++round) {
    for (std::size_t i = 0; i < stream.size(); i += 97) {
      parser.feed(std::span<const std::uint8_t>(stream).subspan(
                      i, std::min<std::size_t>(97, stream.size() - i)),
                  sink);
    }
  }
  EXPECT_EQ((rt::thread_heap_calls() - before).total(), 0U);
  EXPECT_GT(seen, 5000U);
}

}  // namespace
}  // namespace fsae::drivers::xsens
