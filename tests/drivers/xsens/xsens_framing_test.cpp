// Xbus framing: hand-computed frames, extended length, split feeding, resync and counters.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "drivers/xsens/xsens_commands.hpp"
#include "drivers/xsens/xsens_configurator.hpp"
#include "tests/drivers/xsens/xsens_test_util.hpp"

namespace fsae::drivers::xsens {
namespace {

using test::Bytes;

Bytes to_bytes(const TxFrame& f) {
  return Bytes(f.bytes.begin(), f.bytes.begin() + f.size);
}

// Checksums worked by hand: CS = 0x100 - (sum of BID..last data byte mod 0x100).
TEST(XsensBuilders, MatchHandComputedFrames) {
  // FF+30+00 = 0x12F -> CS 0xD1 (also the Movella protocol example's GoToConfig).
  EXPECT_EQ(to_bytes(make_go_to_config()), (Bytes{0xFA, 0xFF, 0x30, 0x00, 0xD1}));
  EXPECT_EQ(to_bytes(make_go_to_measurement()), (Bytes{0xFA, 0xFF, 0x10, 0x00, 0xF1}));
  EXPECT_EQ(to_bytes(make_req_did()), (Bytes{0xFA, 0xFF, 0x00, 0x00, 0x01}));
  EXPECT_EQ(to_bytes(make_wake_up_ack()), (Bytes{0xFA, 0xFF, 0x3F, 0x00, 0xC2}));
  EXPECT_EQ(to_bytes(make_reset()), (Bytes{0xFA, 0xFF, 0x40, 0x00, 0xC1}));
  // FF+D0+02+00+06 = 0x1D7 -> 0x29.
  EXPECT_EQ(to_bytes(make_set_output_mode(0x0006)),
            (Bytes{0xFA, 0xFF, 0xD0, 0x02, 0x00, 0x06, 0x29}));
  // FF+D2+04+80+00+00+49 = 0x29E -> 0x62.
  EXPECT_EQ(to_bytes(make_set_output_settings(0x80000049)),
            (Bytes{0xFA, 0xFF, 0xD2, 0x04, 0x80, 0x00, 0x00, 0x49, 0x62}));
  // 1152 = 0x0480 (100 Hz); FF+04+02+04+80 = 0x189 -> 0x77.
  EXPECT_EQ(to_bytes(make_set_period(1152)), (Bytes{0xFA, 0xFF, 0x04, 0x02, 0x04, 0x80, 0x77}));
  // 921600 baud = code 0x80; FF+18+01+80 = 0x198 -> 0x68.
  EXPECT_EQ(to_bytes(make_set_baudrate(0x80)), (Bytes{0xFA, 0xFF, 0x18, 0x01, 0x80, 0x68}));
  // (0x1020, 0xFFFF), (0x2014, 100): FF+C0+08+10+20+FF+FF+20+14+00+64 = 0x48D -> 0x73.
  const OutputRequest outs[] = {{0x1020, 0xFFFF}, {0x2014, 100}};
  EXPECT_EQ(to_bytes(make_set_output_configuration(outs)),
            (Bytes{0xFA, 0xFF, 0xC0, 0x08, 0x10, 0x20, 0xFF, 0xFF, 0x20, 0x14, 0x00, 0x64, 0x73}));
}

TEST(XsensBuilders, PeriodAndBaudTables) {
  EXPECT_EQ(legacy_period_ticks(100), 1152);
  EXPECT_EQ(legacy_period_ticks(10), 11520);
  EXPECT_EQ(legacy_period_ticks(512), 225);  // the minimum period
  EXPECT_FALSE(legacy_period_ticks(513));
  EXPECT_EQ(legacy_period_ticks(115200.0 / 65535), 65535);  // the longest period
  EXPECT_FALSE(legacy_period_ticks(1.75));
  EXPECT_FALSE(legacy_period_ticks(0));
  EXPECT_EQ(baud_code(115200), 0x02);
  EXPECT_EQ(baud_code(921600), 0x80);
  EXPECT_EQ(baud_code(4800), 0x0B);
  EXPECT_FALSE(baud_code(1000000));
}

TEST(XsensFraming, BuiltFramesParseBack) {
  XsensParser parser;
  const auto events = test::parse_all(parser, to_bytes(make_set_output_mode(0x0006)));
  const auto replies = test::only<XsensReply>(events);
  ASSERT_EQ(replies.size(), 1U);
  EXPECT_EQ(replies[0].mid, 0xD0);
  EXPECT_EQ(replies[0].payload_size, 2);
  EXPECT_EQ(replies[0].payload[1], 0x06);
  EXPECT_EQ(parser.counters().frames, 1U);
  EXPECT_EQ(parser.counters().bytes, 7U);
}

TEST(XsensFraming, ExtendedLengthFrame) {
  Bytes payload(300);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i);
  const Bytes f = test::frame(0x0D, payload);  // Configuration, 300 B: FA FF 0D FF 01 2C ...
  ASSERT_EQ(f[3], 0xFF);
  ASSERT_EQ(f[4], 0x01);
  ASSERT_EQ(f[5], 0x2C);
  XsensParser parser;
  const auto replies = test::only<XsensReply>(test::parse_all(parser, f));
  ASSERT_EQ(replies.size(), 1U);
  EXPECT_EQ(replies[0].payload_size, 300);
  EXPECT_TRUE(replies[0].truncated());  // 256 bytes kept
  EXPECT_EQ(replies[0].payload[255], 255);
  // A short payload may also use the extended form.
  const auto again = test::only<XsensReply>(
      test::parse_all(parser, test::frame(0x31, {}, /*force_extended=*/true)));
  ASSERT_EQ(again.size(), 1U);
  EXPECT_EQ(again[0].mid, 0x31);
  EXPECT_EQ(parser.counters().errors(), 0U);
}

TEST(XsensFraming, SplitAnywhereGivesTheSameFrames) {
  Bytes payload;
  test::packet(payload, 0x1020, {0x12, 0x34});
  const Bytes stream = test::cat({test::frame(0x36, payload), test::frame(0x31, {}),
                                  test::frame(0x0D, Bytes(400, 0x55)), test::frame(0x36, payload)});
  for (std::size_t cut1 = 0; cut1 <= stream.size(); cut1 += 7) {
    for (std::size_t cut2 = cut1; cut2 <= stream.size(); cut2 += 13) {
      XsensParser parser;
      std::vector<test::Event> events;
      const std::span<const std::uint8_t> s(stream);
      parser.feed(s.subspan(0, cut1), test::Collect{&events});
      parser.feed(s.subspan(cut1, cut2 - cut1), test::Collect{&events});
      parser.feed(s.subspan(cut2), test::Collect{&events});
      ASSERT_EQ(events.size(), 4U) << cut1 << " " << cut2;
      EXPECT_EQ(std::get<XsensData>(events[3]).packet_counter, 0x1234);
      EXPECT_EQ(std::get<XsensData>(events[3]).stream_offset, stream.size() - 10);
      EXPECT_EQ(parser.counters().resyncs, 0U);
    }
  }
  // Byte by byte.
  XsensParser parser;
  std::vector<test::Event> events;
  for (const std::uint8_t b : stream) parser.feed(std::span(&b, 1), test::Collect{&events});
  EXPECT_EQ(events.size(), 4U);
}

TEST(XsensFraming, BadChecksumIsReportedAndTheNextFrameFound) {
  Bytes bad = test::frame(0x31, {});
  bad.back() = static_cast<std::uint8_t>(bad.back() + 1);
  const Bytes good = test::frame(0x11, {});
  XsensParser parser;
  const auto events = test::parse_all(parser, test::cat({bad, good}));
  ASSERT_EQ(events.size(), 2U);
  const auto& err = std::get<ParseError>(events[0]);
  EXPECT_STREQ(err.reason, "bad checksum");
  EXPECT_EQ(err.offset, 0U);
  EXPECT_EQ(std::get<XsensReply>(events[1]).mid, 0x11);
  EXPECT_EQ(std::get<XsensReply>(events[1]).stream_offset, bad.size());
  const ParserCounters c = parser.counters();
  EXPECT_EQ(c.checksum_errors, 1U);
  EXPECT_EQ(c.resyncs, 1U);
  EXPECT_EQ(c.discarded_bytes, bad.size());  // every byte of the bad frame, none of the good
  EXPECT_EQ(c.frames, 1U);
}

TEST(XsensFraming, GarbageAndStrayPreamblesAreSkipped) {
  const Bytes garbage{0x00, 0x13, 0xFA, 0x00, 0xFA, 0xFA, 0x77, 0xFF};
  const Bytes good = test::frame(0x31, {});
  XsensParser parser;
  const auto events = test::parse_all(parser, test::cat({garbage, good, garbage, good}));
  EXPECT_EQ(test::only<XsensReply>(events).size(), 2U);
  EXPECT_TRUE(test::only<ParseError>(events).empty());  // 0xFA not followed by 0xFF: no frame
  const ParserCounters c = parser.counters();
  EXPECT_EQ(c.resyncs, 2U);
  EXPECT_EQ(c.discarded_bytes, 2 * garbage.size());
  EXPECT_EQ(c.frames, 2U);
}

TEST(XsensFraming, OversizedFrameIsRejectedBeyondTheDeclaredMaximum) {
  XsensParserConfig config;
  config.max_payload_bytes = 100;
  const Bytes at_limit = test::frame(0x0D, Bytes(100, 1));
  const Bytes over = test::frame(0x0D, Bytes(101, 1));
  XsensParser parser(config);
  const auto events = test::parse_all(parser, test::cat({at_limit, over, test::frame(0x11, {})}));
  const auto errors = test::only<ParseError>(events);
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_STREQ(errors[0].reason, "oversized frame");
  EXPECT_EQ(errors[0].offset, at_limit.size());
  EXPECT_EQ(test::only<XsensReply>(events).size(), 2U);
  EXPECT_EQ(parser.counters().oversized, 1U);
}

TEST(XsensFraming, HugeExtendedLengthNeverGrowsTheBuffer) {
  XsensParser parser;                                // capacity 2048
  Bytes stream{0xFA, 0xFF, 0x36, 0xFF, 0xFF, 0xFF};  // declares 65535 bytes
  const Bytes good = test::frame(0x11, {});
  const auto events = test::parse_all(parser, test::cat({stream, good}));
  EXPECT_EQ(parser.counters().oversized, 1U);
  EXPECT_EQ(test::only<XsensReply>(events).size(), 1U);
  EXPECT_EQ(parser.counters().discarded_bytes, stream.size());
}

TEST(XsensFraming, TruncatedFrameThenAGoodOneResyncs) {
  const Bytes full = test::frame(0x0D, Bytes(40, 0x10));
  const Bytes truncated(full.begin(), full.begin() + 20);
  const Bytes good = test::frame(0x11, {});
  XsensParser parser;
  // The truncated frame swallows the good frame's bytes as its own payload, fails its
  // checksum, and the parser rescans from the byte after its preamble.
  const auto events =
      test::parse_all(parser, test::cat({truncated, good, good, good, good, good, good}));
  EXPECT_EQ(test::only<XsensReply>(events).size(), 6U);
  EXPECT_EQ(parser.counters().checksum_errors, 1U);
  EXPECT_EQ(parser.counters().resyncs, 1U);
  EXPECT_EQ(parser.counters().discarded_bytes, truncated.size());
  EXPECT_EQ(parser.counters().frames, 6U);
}

}  // namespace
}  // namespace fsae::drivers::xsens

namespace fsae::drivers::xsens {
namespace {

TEST(XsensNames, MessageAndErrorTables) {
  EXPECT_STREQ(mid_name(0x31), "GoToConfigAck");
  EXPECT_STREQ(mid_name(0xC1), "OutputConfiguration");
  EXPECT_EQ(mid_name(0x99), nullptr);
  EXPECT_STREQ(error_code_text(3), "invalid period");
  EXPECT_STREQ(error_code_text(32), "bad baud rate");
  EXPECT_STREQ(error_code_text(200), "unknown error code");
  EXPECT_STREQ(step_name(ConfigStep::set_output_settings), "SetOutputSettings");
}

}  // namespace
}  // namespace fsae::drivers::xsens
