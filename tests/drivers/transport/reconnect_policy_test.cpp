#include "drivers/transport/reconnect_policy.hpp"

#include <gtest/gtest.h>

namespace fsae::drivers {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(TransportReconnectPolicy, DoublesUpToTheCapAndResetsOnSuccess) {
  ReconnectPolicy p(BackoffParams{100 * kMs, 350 * kMs});
  EXPECT_TRUE(p.may_attempt(0));
  p.on_failure(1000 * kMs);
  EXPECT_FALSE(p.may_attempt(1100 * kMs - 1));  // just under the 100 ms back-off
  EXPECT_TRUE(p.may_attempt(1100 * kMs));       // exactly at it
  p.on_failure(1100 * kMs);
  EXPECT_EQ(p.next_attempt_ns(), 1300 * kMs);  // 200 ms
  p.on_failure(1300 * kMs);
  EXPECT_EQ(p.next_attempt_ns(), 1650 * kMs);  // capped at 350 ms, not 400
  p.on_failure(1650 * kMs);
  EXPECT_EQ(p.next_attempt_ns(), 2000 * kMs);  // stays at the cap
  p.on_success();
  EXPECT_TRUE(p.may_attempt(0));
  p.on_failure(5000 * kMs);
  EXPECT_EQ(p.next_attempt_ns(), 5100 * kMs);  // back to the minimum
}

}  // namespace
}  // namespace fsae::drivers
