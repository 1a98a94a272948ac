// The joystick's pure half: normalisation (deadband, inversion, clamp) at and around every
// boundary, events applied to the state, the dead-man rule, and records cut from a byte stream
// at any split. The limits are written again here, independently of the code.
#include "basestation/joystick_input.hpp"

#include <gtest/gtest.h>
#include <linux/input.h>

#include <cstring>
#include <vector>

namespace fsae::basestation {
namespace {

AxisConfig stick() {
  return {ABS_X, -100, 100, false, 0.1};
}
AxisConfig pedal() {
  return {ABS_RZ, 0, 1000, false, 0.1};
}

TEST(JoystickNormalise, ACentredAxisSpansMinusOneToOneWithItsDeadbandRescaled) {
  const AxisConfig a = stick();
  EXPECT_DOUBLE_EQ(normalise_centred(-100, a), -1.0);
  EXPECT_DOUBLE_EQ(normalise_centred(100, a), 1.0);
  EXPECT_DOUBLE_EQ(normalise_centred(0, a), 0.0);
  // Deadband 0.1 of the half travel: raw 10 is its edge; just over it leaves 0 smoothly.
  EXPECT_DOUBLE_EQ(normalise_centred(9, a), 0.0);
  EXPECT_DOUBLE_EQ(normalise_centred(-9, a), 0.0);
  EXPECT_NEAR(normalise_centred(11, a), (0.11 - 0.1) / 0.9, 1e-12);
  EXPECT_NEAR(normalise_centred(-55, a), -(0.55 - 0.1) / 0.9, 1e-12);
  EXPECT_NEAR(normalise_centred(55, a), (0.55 - 0.1) / 0.9, 1e-12);
}

TEST(JoystickNormalise, OutOfRangeRawValuesClampAndInversionMirrors) {
  AxisConfig a = stick();
  EXPECT_DOUBLE_EQ(normalise_centred(-5000, a), -1.0);
  EXPECT_DOUBLE_EQ(normalise_centred(5000, a), 1.0);
  a.invert = true;
  EXPECT_DOUBLE_EQ(normalise_centred(-100, a), 1.0);
  EXPECT_DOUBLE_EQ(normalise_centred(100, a), -1.0);
  AxisConfig p = pedal();
  EXPECT_DOUBLE_EQ(normalise_pedal(-1, p), 0.0);
  EXPECT_DOUBLE_EQ(normalise_pedal(1001, p), 1.0);
  p.invert = true;  // a pedal that rests at its raw maximum
  EXPECT_DOUBLE_EQ(normalise_pedal(1000, p), 0.0);
  EXPECT_DOUBLE_EQ(normalise_pedal(0, p), 1.0);
}

TEST(JoystickNormalise, APedalSpansZeroToOneWithItsDeadbandAtRest) {
  const AxisConfig p = pedal();
  EXPECT_DOUBLE_EQ(normalise_pedal(0, p), 0.0);
  EXPECT_DOUBLE_EQ(normalise_pedal(99, p), 0.0);
  EXPECT_NEAR(normalise_pedal(101, p), (0.101 - 0.1) / 0.9, 1e-12);
  EXPECT_NEAR(normalise_pedal(550, p), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(normalise_pedal(1000, p), 1.0);
}

TEST(JoystickNormalise, ADegenerateRangeReadsZeroAndAFullRangeDoesNotOverflow) {
  const AxisConfig flat{ABS_X, 5, 5, false, 0};
  EXPECT_DOUBLE_EQ(normalise_centred(5, flat), 0.0);
  EXPECT_DOUBLE_EQ(normalise_pedal(9, flat), 0.0);
  const AxisConfig wide{ABS_X, -2147483647, 2147483647, false, 0};
  EXPECT_DOUBLE_EQ(normalise_centred(2147483647, wide), 1.0);
  EXPECT_DOUBLE_EQ(normalise_centred(-2147483647, wide), -1.0);
  JoystickConfig c;
  c.steering = wide;
  EXPECT_DOUBLE_EQ(normalise_centred(resting_state(c).steering_raw, wide), 0.0);
}

JoystickConfig config(int deadman) {
  JoystickConfig c;
  c.steering = stick();
  c.throttle = pedal();
  c.brake = {ABS_Z, 0, 1000, true, 0.1};  // rests at max
  c.deadman_button = deadman;
  return c;
}

TEST(JoystickState, AxesFollowTheirCodesFromRestAndOtherEventsChangeNothing) {
  const JoystickConfig c = config(0);
  JoystickState s = resting_state(c);
  StickOutput o = output(s, c);
  EXPECT_DOUBLE_EQ(o.steering, 0.0);
  EXPECT_DOUBLE_EQ(o.throttle, 0.0);
  EXPECT_DOUBLE_EQ(o.brake, 0.0) << "the inverted brake rests at its max: released";
  EXPECT_TRUE(o.deadman_held) << "no dead-man button configured: always held";
  EXPECT_TRUE(apply(s, {EV_ABS, ABS_X, 100}, c));
  EXPECT_TRUE(apply(s, {EV_ABS, ABS_RZ, 1000}, c));
  EXPECT_TRUE(apply(s, {EV_ABS, ABS_Z, 0}, c));
  EXPECT_FALSE(apply(s, {EV_ABS, ABS_Y, 77}, c));
  EXPECT_FALSE(apply(s, {EV_KEY, BTN_SOUTH, 1}, c));
  EXPECT_FALSE(apply(s, {EV_SYN, SYN_REPORT, 0}, c));
  EXPECT_FALSE(apply(s, {EV_SYN, SYN_DROPPED, 0}, c));
  o = output(s, c);
  EXPECT_DOUBLE_EQ(o.steering, 1.0);
  EXPECT_DOUBLE_EQ(o.throttle, 1.0);
  EXPECT_DOUBLE_EQ(o.brake, 1.0);
  EXPECT_EQ(s.events, 7U);
  EXPECT_EQ(s.syn_dropped, 1U);
}

TEST(JoystickState, TheDeadmanIsHeldOnlyWhileItsButtonIsDown) {
  const JoystickConfig c = config(BTN_TR);
  JoystickState s = resting_state(c);
  EXPECT_FALSE(output(s, c).deadman_held) << "not pressed yet";
  EXPECT_TRUE(apply(s, {EV_KEY, BTN_TR, 1}, c));
  EXPECT_TRUE(output(s, c).deadman_held);
  EXPECT_TRUE(apply(s, {EV_KEY, BTN_TR, 2}, c)) << "autorepeat keeps it held";
  EXPECT_TRUE(output(s, c).deadman_held);
  EXPECT_FALSE(apply(s, {EV_KEY, BTN_TL, 0}, c)) << "another button";
  EXPECT_TRUE(output(s, c).deadman_held);
  EXPECT_TRUE(apply(s, {EV_KEY, BTN_TR, 0}, c));
  EXPECT_FALSE(output(s, c).deadman_held);
}

std::vector<std::uint8_t> records(const std::vector<InputEvent>& events) {
  std::vector<std::uint8_t> bytes;
  for (const InputEvent& e : events) {
    input_event raw{};
    raw.type = e.type;
    raw.code = e.code;
    raw.value = e.value;
    const auto* p = reinterpret_cast<const std::uint8_t*>(&raw);
    bytes.insert(bytes.end(), p, p + sizeof raw);
  }
  return bytes;
}

TEST(JoystickParser, RecordsSplitAnywhereComeOutWholeAndInOrder) {
  const std::vector<InputEvent> sent = {
      {EV_ABS, ABS_X, -32768}, {EV_ABS, ABS_RZ, 512}, {EV_KEY, BTN_TR, 1}, {EV_SYN, 0, 0}};
  const std::vector<std::uint8_t> bytes = records(sent);
  ASSERT_EQ(bytes.size(), sent.size() * EventParser::kRecordBytes);
  for (std::size_t split = 0; split <= bytes.size(); ++split) {
    EventParser parser;
    std::vector<InputEvent> got;
    const auto take = [&](const InputEvent& e) { got.push_back(e); };
    parser.feed(std::span(bytes.data(), split), take);
    parser.feed(std::span(bytes.data() + split, bytes.size() - split), take);
    ASSERT_EQ(got.size(), sent.size()) << "split at " << split;
    for (std::size_t i = 0; i < sent.size(); ++i) {
      EXPECT_EQ(got[i].type, sent[i].type);
      EXPECT_EQ(got[i].code, sent[i].code);
      EXPECT_EQ(got[i].value, sent[i].value);
    }
  }
}

TEST(JoystickParser, AResetDropsAPartialRecord) {
  const std::vector<std::uint8_t> bytes = records({{EV_ABS, ABS_X, 7}});
  EventParser parser;
  int n = 0;
  parser.feed(std::span(bytes.data(), 10), [&](const InputEvent&) { ++n; });
  parser.reset();  // the device was reopened: its half record is gone
  parser.feed(bytes, [&](const InputEvent& e) {
    ++n;
    EXPECT_EQ(e.value, 7);
  });
  EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace fsae::basestation
