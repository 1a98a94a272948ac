// The low-level writer's send policy on a scripted clock: send at once, repeat while fresh,
// silent when stale, a refused command forgotten. Limits written here independently.
#include "drivers/reader/lowlevel_send_policy.hpp"

#include <gtest/gtest.h>

namespace fsae::drivers {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kStale = 150 * kMs;
constexpr std::int64_t kResend = 50 * kMs;

msg::ActuatorCommand issued_at(std::int64_t t_ns, int steer = 3) {
  msg::ActuatorCommand c{};
  c.issued_ns = t_ns;
  c.steer_cmd = static_cast<std::int16_t>(steer);
  c.throttle_cmd = 7;
  return c;
}

TEST(LowLevelSendPolicy, NothingBeforeTheFirstCommand) {
  LowLevelSendPolicy p({kStale, kResend});
  const SendDecision d = p.decide(5 * kMs);
  EXPECT_FALSE(d.send);
  EXPECT_TRUE(d.stale);
  EXPECT_EQ(d.next_wake_ns, 5 * kMs + kResend);
}

TEST(LowLevelSendPolicy, ANewCommandIsSentAtOnceEvenJustAfterTheLastSend) {
  LowLevelSendPolicy p({kStale, kResend});
  p.on_command(issued_at(100 * kMs, 1));
  EXPECT_TRUE(p.decide(100 * kMs).send);
  p.on_command(issued_at(101 * kMs, 2));
  const SendDecision d = p.decide(101 * kMs);  // 1 ms later: not held back to a period
  ASSERT_TRUE(d.send);
  EXPECT_TRUE(d.first_send);
  EXPECT_EQ(d.command.steer_cmd, 2);
  EXPECT_EQ(d.command.throttle_cmd, 7);
}

TEST(LowLevelSendPolicy, RepeatsEveryResendPeriodWhileFreshAndStopsJustPastStale) {
  LowLevelSendPolicy p({kStale, kResend});
  p.on_command(issued_at(0));
  ASSERT_TRUE(p.decide(0).send);
  EXPECT_FALSE(p.decide(kResend - 1).send) << "just under the resend period";
  const SendDecision repeat = p.decide(kResend);
  EXPECT_TRUE(repeat.send) << "at the resend period";
  EXPECT_FALSE(repeat.first_send);
  EXPECT_TRUE(p.decide(3 * kResend).send) << "150 ms old is exactly the limit: still fresh";
  const SendDecision late = p.decide(kStale + 1);
  EXPECT_FALSE(late.send);
  EXPECT_TRUE(late.stale);
  EXPECT_FALSE(p.decide(kStale + kResend).send) << "stays silent";
  // A new command revives it.
  p.on_command(issued_at(kStale + kResend));
  EXPECT_TRUE(p.decide(kStale + kResend).send);
}

TEST(LowLevelSendPolicy, WakesJustPastTheStaleLimitWhenThatComesBeforeTheNextRepeat) {
  LowLevelSendPolicy p({kStale, kResend});
  p.on_command(issued_at(0));
  (void)p.decide(140 * kMs);  // sent 140 ms after issue: the repeat would be due at 190 ms
  const SendDecision d = p.decide(141 * kMs);
  EXPECT_FALSE(d.send);
  EXPECT_EQ(d.next_wake_ns, kStale + 1);
}

TEST(LowLevelSendPolicy, ARejectedCommandIsNeverRetried) {
  LowLevelSendPolicy p({kStale, kResend});
  p.on_command(issued_at(0));
  ASSERT_TRUE(p.decide(0).send);
  p.on_rejected();
  EXPECT_FALSE(p.decide(kResend).send);
  EXPECT_FALSE(p.decide(2 * kResend).send);
}

}  // namespace
}  // namespace fsae::drivers
