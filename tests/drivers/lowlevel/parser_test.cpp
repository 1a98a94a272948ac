// Hand-written Arduino output (the firmware's print statements, research/original-system.md
// §2.4) fed whole, split at every byte, with garbage, CR LF and over-long lines.
#include <gtest/gtest.h>

#include <string>

#include "collector.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::drivers::lowlevel {
namespace {

using test::bytes;
using test::Collector;
using test::parse;

// One status block exactly as the firmware prints it (servo off 2010 us, throttle off 50).
constexpr std::string_view kStatusBlock =
    "Servo value: 2010.  Accelerate value: 50.  Servo on: 0\n"
    "Steer target: 509.  Steer value: 507.  Steering PWM: -10.\n"
    "Emergency brake: 1\n"
    "\n";

TEST(LowLevelParser, AckEchoesOfEveryCommand) {
  Parser p;
  const auto c = parse("ACKS-45\nACKS127\nACKS-128\nACKB255\nACKA0\nACKR0\nACKB256\n", p);
  const auto acks = c.all<Ack>();
  ASSERT_EQ(acks.size(), 7U);
  EXPECT_EQ(acks[0].command, Command::steer);
  EXPECT_EQ(acks[0].value, -45);
  EXPECT_EQ(acks[1].value, 127);
  EXPECT_EQ(acks[2].value, -128);
  EXPECT_EQ(acks[3].command, Command::brake);
  EXPECT_EQ(acks[3].value, 255);
  EXPECT_EQ(acks[4].command, Command::accelerate);
  EXPECT_EQ(acks[5].command, Command::reset);
  EXPECT_EQ(acks[6].value, 256);  // echoed before the firmware clamps it
  EXPECT_EQ(p.counters().frames, 7U);
  EXPECT_EQ(p.counters().errors(), 0U);
}

TEST(LowLevelParser, AckBoundariesOfTheFiveDigitBuffer) {
  Parser p;
  const auto c = parse("ACKS99999\nACKS-99999\nACKS100000\nACKS\nACKX5\nACKS1a\nACK\n", p);
  const auto acks = c.all<Ack>();
  ASSERT_EQ(acks.size(), 2U);
  EXPECT_EQ(acks[0].value, 99999);
  EXPECT_EQ(acks[1].value, -99999);
  EXPECT_EQ(c.all<ParseError>().size(), 5U);
  EXPECT_EQ(p.counters().malformed, 5U);
}

TEST(LowLevelParser, EveryErrorCodeWithItsMeaning) {
  Parser p;
  const auto c = parse("ER0\nER1\nER2\nER3\nER4\nER5\nER6\n", p);
  const auto errors = c.all<ErrorReport>();
  ASSERT_EQ(errors.size(), 7U);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(static_cast<int>(errors[i].code), i);
  EXPECT_STREQ(meaning(ErrorCode::command_timeout), "no new command within the timeout");
  EXPECT_STREQ(meaning(ErrorCode::command_too_long),
               "command too long (more than 5 digits), ignored");
  EXPECT_STREQ(meaning(ErrorCode::watchdog), "watchdog timeout, emergency brake engaged");
  for (int i = 0; i < 7; ++i) {
    EXPECT_STRNE(meaning(static_cast<ErrorCode>(i)), "unknown error code");
  }
}

TEST(LowLevelParser, BadErrorCodesAreMalformed) {
  Parser p;
  const auto c = parse("ER7\nER\nER55\nERx\n", p);
  EXPECT_TRUE(c.all<ErrorReport>().empty());
  EXPECT_EQ(p.counters().malformed, 4U);
}

TEST(LowLevelParser, BootLine) {
  Parser p;
  const auto c = parse("Finished booting\n", p);
  EXPECT_EQ(c.all<Booted>().size(), 1U);
}

TEST(LowLevelParser, StatusBlockBecomesOneStruct) {
  Parser p;
  const auto c = parse(kStatusBlock, p);
  const auto s = c.all<Status>();
  ASSERT_EQ(s.size(), 1U);
  EXPECT_EQ(s[0].brake_servo_us, 2010);
  EXPECT_EQ(s[0].throttle_pwm, 50);
  EXPECT_FALSE(s[0].brake_servo_on);
  EXPECT_EQ(s[0].steer_target_counts, 509);
  EXPECT_EQ(s[0].steer_position_counts, 507);
  EXPECT_EQ(s[0].steer_pwm, -10);
  EXPECT_TRUE(s[0].emergency_brake);
  EXPECT_EQ(s[0].lines, 3U);
  EXPECT_EQ(s[0].present, field_brake_servo | field_throttle_pwm | field_brake_servo_on |
                              field_steer_target | field_steer_position | field_steer_pwm |
                              field_emergency_brake);
  EXPECT_EQ(p.counters().frames, 1U);
  EXPECT_EQ(p.counters().unknown, 0U);
}

TEST(LowLevelParser, StatusWithWheelSpeedsAndExtraFields) {
  Parser p;
  const auto c = parse(
      "Front wheel speed: 1.25.  Rear wheel speed: 0.  Motor temp: 41\n"
      "Emergency brake: 0\n\n",
      p);
  const auto s = c.all<Status>();
  ASSERT_EQ(s.size(), 1U);
  EXPECT_DOUBLE_EQ(s[0].wheel_speed_front_raw, 1.25);
  EXPECT_DOUBLE_EQ(s[0].wheel_speed_rear_raw, 0.0);
  EXPECT_EQ(s[0].unknown_fields, 1U);
  EXPECT_EQ(s[0].present, field_wheel_speed_front | field_wheel_speed_rear | field_emergency_brake);
}

TEST(LowLevelParser, StatusMissingLinesAndLostBlankLine) {
  Parser p;
  // Block 1 lacks its second line and its blank line; block 2 starts with a repeated field.
  const auto c = parse(
      "Servo value: 1965.  Accelerate value: 50.  Servo on: 1\n"
      "Emergency brake: 1\n"
      "Servo value: 2010.  Accelerate value: 120.  Servo on: 0\n"
      "ACKS10\n",
      p);
  ASSERT_EQ(c.events.size(), 3U);
  const auto s = c.all<Status>();
  ASSERT_EQ(s.size(), 2U);
  EXPECT_EQ(s[0].brake_servo_us, 1965);
  EXPECT_TRUE(s[0].emergency_brake);
  EXPECT_EQ(s[0].present & field_steer_target, 0U);
  EXPECT_EQ(s[1].throttle_pwm, 120);
  EXPECT_EQ(s[1].present & field_emergency_brake, 0U);
  EXPECT_TRUE(std::holds_alternative<Ack>(c.events[2]));  // the block was emitted before it
}

TEST(LowLevelParser, FinishEmitsAnOpenBlock) {
  Parser p;
  Collector c;
  p.feed(bytes("Emergency brake: 0\n"), c);
  EXPECT_TRUE(c.events.empty());
  p.finish(c);
  EXPECT_EQ(c.all<Status>().size(), 1U);
  p.finish(c);
  EXPECT_EQ(c.all<Status>().size(), 1U);
}

TEST(LowLevelParser, BadStatusLinesAreMalformed) {
  Parser p;
  const auto c = parse(
      "Servo on: 2\nSteer target: 5.5.\nServo value: x\nServo value: 1.  Servo value: 2\n"
      "Steer value: 5junk\nEmergency brake: -1\n",
      p);
  EXPECT_EQ(p.counters().malformed, 6U);
  EXPECT_TRUE(c.all<Status>().empty());
}

TEST(LowLevelParser, DebugAndUnknownLinesAreCountedAndKept) {
  Parser p;
  const auto c = parse("ENA:0\nENB:1\nINA:1\nINB:0\nhello\n", p);
  const auto u = c.all<UnknownLine>();
  ASSERT_EQ(u.size(), 5U);
  EXPECT_EQ(std::string(u[0].text.data(), u[0].length), "ENA:0");
  EXPECT_EQ(p.counters().unknown, 5U);
  EXPECT_EQ(p.counters().frames, 0U);
}

TEST(LowLevelParser, CrLfAndLfBothAccepted) {
  Parser p;
  const auto c = parse("ACKS1\r\nER5\r\nServo value: 2010\r\n\r\nACKA3\n", p);
  EXPECT_EQ(c.all<Ack>().size(), 2U);
  EXPECT_EQ(c.all<ErrorReport>().size(), 1U);
  EXPECT_EQ(c.all<Status>().size(), 1U);
  EXPECT_EQ(p.counters().errors(), 0U);
}

TEST(LowLevelParser, LineLengthBoundary) {
  // kMaxLineBytes (96) is accepted, with or without CR; 97 is oversized.
  const std::string max(96, 'x');
  const std::string over(97, 'y');
  Parser p;
  auto c = parse(max + "\n" + max + "\r\n" + over + "\n" + over + "\r\nACKS2\n", p);
  EXPECT_EQ(c.all<UnknownLine>().size(), 2U);
  const auto errors = c.all<ParseError>();
  ASSERT_EQ(errors.size(), 2U);
  EXPECT_STREQ(errors[0].reason, "line too long");
  EXPECT_EQ(errors[0].offset, 2U * 97U + 1U);  // after "max\n" and "max\r\n"
  EXPECT_EQ(errors[1].offset, 2U * 97U + 1U + 98U);
  EXPECT_EQ(p.counters().oversized, 2U);
  ASSERT_EQ(c.all<Ack>().size(), 1U);  // resynchronised at the next line
}

TEST(LowLevelParser, VeryLongGarbageResyncsWithoutGrowing) {
  Parser p;
  std::string junk(100000, 'Z');
  auto c = parse(junk + "\nACKB7\n", p);
  EXPECT_EQ(p.counters().oversized, 1U);
  EXPECT_EQ(p.counters().discarded_bytes, 100001U);
  ASSERT_EQ(c.all<Ack>().size(), 1U);
  EXPECT_EQ(c.all<Ack>()[0].value, 7);
}

TEST(LowLevelParser, BinaryGarbageIsMalformedThenResyncs) {
  Parser p;
  const std::string garbage(
      "\x00\xff\x01"
      "ACKS1\x7f",
      9);
  auto c = parse(garbage + "\nER2\n", p);
  EXPECT_EQ(p.counters().malformed, 1U);
  ASSERT_EQ(c.all<ErrorReport>().size(), 1U);
  // After ER0 the firmware echoes "ACK" + the NUL command byte: malformed, not an Ack.
  c = parse(std::string("ACK\0"
                        "12\n",
                        7),
            p);
  EXPECT_EQ(p.counters().malformed, 2U);
}

TEST(LowLevelParser, SplitAnywhereGivesTheSameEvents) {
  const std::string stream = std::string("Finished booting\r\nACKS-45\nACKB0\nACKA200\n") +
                             std::string(kStatusBlock) + "ENA:0\nER5\n" + std::string(120, 'q') +
                             "\nER1\n";
  Parser whole;
  const auto reference = parse(stream, whole);
  ASSERT_EQ(reference.events.size(), 9U);
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    Parser p;
    Collector c;
    p.feed(bytes(std::string_view(stream).substr(0, cut)), c);
    p.feed(bytes(std::string_view(stream).substr(cut)), c);
    ASSERT_EQ(c.events.size(), reference.events.size()) << "cut at " << cut;
    for (std::size_t i = 0; i < c.events.size(); ++i) {
      ASSERT_EQ(c.events[i].index(), reference.events[i].index()) << "cut " << cut;
    }
    EXPECT_EQ(p.counters().frames, whole.counters().frames);
  }
  // One byte at a time.
  Parser p;
  Collector c;
  for (char ch : stream) p.feed(bytes(std::string_view(&ch, 1)), c);
  EXPECT_EQ(c.events.size(), reference.events.size());
}

TEST(LowLevelParser, NoHeapCallsPerMessage) {
  ASSERT_TRUE(rt::alloc_counting_active());
  Parser p;
  std::string stream;
  for (int i = 0; i < 50; ++i) {
    stream += "ACKS-45\nACKB0\nACKA200\nER3\nENA:0\n";
    stream += kStatusBlock;
    stream += std::string(200, 'g') + "\n";
  }
  std::uint64_t seen = 0;
  auto sink = [&](const auto&) { ++seen; };
  const auto before = rt::thread_heap_calls();
  p.feed(bytes(stream), sink);
  EXPECT_EQ((rt::thread_heap_calls() - before).total(), 0U);
  EXPECT_EQ(seen, 50U * 7U);
}

}  // namespace
}  // namespace fsae::drivers::lowlevel
