// The live stream's fan-out: a client that keeps up gets every event; one whose queue is full
// is dropped at the next event (counted), never queued beyond its capacity; others unharmed.
#include "operator/sse_hub.hpp"

#include <gtest/gtest.h>

namespace fsae::op {
namespace {

TEST(SseHub, AClientThatFallsBehindIsDroppedAtItsCapacityAndOthersAreServed) {
  constexpr std::size_t kCapacity = 4;
  SseHub hub(kCapacity);
  auto reader = hub.add(), stalled = hub.add();
  std::string e;
  for (std::size_t i = 0; i < kCapacity; ++i) {
    // (to_string alone: GCC 12's -Wrestrict misfires on "e" + to_string(i))
    const std::string event = std::to_string(i);
    hub.publish(event);
    ASSERT_TRUE(reader->pop_blocking(e, 0));
    EXPECT_EQ(e, event);
  }
  EXPECT_TRUE(stalled->open()) << "exactly full is not behind";
  EXPECT_EQ(hub.stats().dropped, 0U);
  hub.publish("one too many");
  EXPECT_FALSE(stalled->open());
  EXPECT_FALSE(stalled->pop_blocking(e, 0)) << "a dropped client gets nothing more";
  EXPECT_EQ(hub.stats().dropped, 1U);
  EXPECT_EQ(hub.stats().clients, 1U);
  ASSERT_TRUE(reader->pop_blocking(e, 0));
  EXPECT_EQ(e, "one too many");
  hub.remove(reader);
  EXPECT_EQ(hub.stats().clients, 0U);
  EXPECT_FALSE(hub.has_clients());
}

TEST(SseHub, ClosingWakesAWaitingClient) {
  SseHub hub(4);
  auto c = hub.add();
  hub.close_all();
  std::string e;
  EXPECT_FALSE(c->pop_blocking(e, 10'000)) << "returns at once, not after the timeout";
  EXPECT_FALSE(c->open());
}

}  // namespace
}  // namespace fsae::op
