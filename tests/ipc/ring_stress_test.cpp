// Two-thread stress of SpscRing: millions of self-checking items, sequence and checksum checked
// on every one, and drop accounting under contention. Built into ipc_integration_tests and run
// under TSan, which checks the memory ordering (a missing acquire/release is reported as a data
// race on the slots). Every spin loop has a time limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>

#include "ipc/spsc_ring.hpp"
#include "test_support.hpp"

namespace fsae::ipc {
namespace {

using test_support::Backoff;
using test_support::Deadline;
using test_support::Item;
using test_support::item_valid;
using test_support::kStressScale;
using test_support::make_item;

constexpr auto kBudget = std::chrono::seconds(60);

struct ConsumerTally {
  std::uint64_t received = 0;
  std::uint64_t out_of_order = 0;  // seq not exactly previous + 1 (lossless) or not increasing
  std::uint64_t corrupt = 0;       // checksum or payload mismatch
  bool timed_out = false;
};

// The producer retries a refused push, so nothing is lost; every refusal is still a drop.
template <std::size_t Capacity>
void run_lossless(std::uint64_t items) {
  auto ring = std::make_unique<SpscRing<Item, Capacity>>();
  std::uint64_t refused = 0;
  std::atomic<bool> producer_timed_out{false};
  std::thread producer([&] {
    const Deadline deadline(kBudget);
    Backoff backoff;
    for (std::uint64_t seq = 0; seq < items; ++seq) {
      const Item item = make_item(seq);
      while (!ring->try_push(item)) {
        ++refused;
        if ((refused & 0x3ff) == 0 && deadline.expired()) {
          producer_timed_out = true;
          return;
        }
        backoff.pause();
      }
    }
  });

  ConsumerTally tally;
  const Deadline deadline(kBudget);
  std::uint64_t misses = 0;
  Backoff backoff;
  while (tally.received < items) {
    Item out;
    if (!ring->try_pop(out)) {
      if ((++misses & 0x3ff) == 0 && (deadline.expired() || producer_timed_out)) {
        tally.timed_out = true;
        break;
      }
      backoff.pause();
      continue;
    }
    if (out.seq != tally.received) {
      ++tally.out_of_order;
    }
    if (!item_valid(out)) {
      ++tally.corrupt;
    }
    ++tally.received;
  }
  producer.join();

  EXPECT_FALSE(tally.timed_out || producer_timed_out) << "stress run exceeded its time limit";
  EXPECT_EQ(tally.received, items);
  EXPECT_EQ(tally.out_of_order, 0u);
  EXPECT_EQ(tally.corrupt, 0u);
  EXPECT_EQ(ring->drops(), refused) << "every refused push is counted, and nothing else";
  EXPECT_EQ(ring->pushed(), items);
  Item extra;
  EXPECT_FALSE(ring->try_pop(extra)) << "no phantom items after the last one";
}

TEST(ipc_RingStress, LosslessSixtyFourByteItemsKeepOrderAndChecksums) {
  run_lossless<1024>(4'000'000 / kStressScale);
}

// Capacity 2: the producer sees "full" and the consumer "empty" almost every time, so the
// producer's refresh of its cached read index and the consumer's stale-stamp check are
// exercised millions of times.
TEST(ipc_RingStress, TinyRingCrossesFullAndEmptyConstantly) {
  run_lossless<2>(1'000'000 / kStressScale);
}

// The producer never retries (the reader-thread policy: drop the newest). The consumer must
// see strictly increasing sequences, and received + drops must account for every attempt.
TEST(ipc_RingStress, LossyProducerCountsEveryRefusedPush) {
  const std::uint64_t attempts = 2'000'000 / kStressScale;
  auto ring = std::make_unique<SpscRing<Item, 64>>();
  std::atomic<bool> producer_done{false};
  std::uint64_t refused = 0;
  std::thread producer([&] {
    for (std::uint64_t seq = 0; seq < attempts; ++seq) {
      if (!ring->try_push(make_item(seq))) {
        ++refused;
      }
    }
    producer_done.store(true, std::memory_order_release);
  });

  ConsumerTally tally;
  const Deadline deadline(kBudget);
  std::uint64_t last_seq = 0;
  Backoff backoff;
  for (;;) {
    // Read the flag before popping: once it is set, every push is visible, so an empty ring
    // after it really is the end.
    const bool done = producer_done.load(std::memory_order_acquire);
    Item out;
    if (ring->try_pop(out)) {
      if (tally.received > 0 && out.seq <= last_seq) {
        ++tally.out_of_order;
      }
      if (!item_valid(out)) {
        ++tally.corrupt;
      }
      last_seq = out.seq;
      ++tally.received;
    } else if (done) {
      break;
    } else if (deadline.expired()) {
      tally.timed_out = true;
      break;
    } else {
      backoff.pause();
    }
  }
  producer.join();

  EXPECT_FALSE(tally.timed_out);
  EXPECT_EQ(tally.out_of_order, 0u);
  EXPECT_EQ(tally.corrupt, 0u);
  EXPECT_EQ(ring->drops(), refused);
  EXPECT_EQ(tally.received + ring->drops(), attempts);
  EXPECT_EQ(ring->pushed(), tally.received);
  RecordProperty("drops", static_cast<int>(refused));
}

// A third thread watches while exactly one item is ever in flight: the producer pushes the next
// item only after the consumer has taken the previous one. The producer publishes its index
// after the item's stamp, so the consumer can be one ahead of that index for a moment; the
// monitor must then see an empty ring, never a wrapped-around "full" one, and pushed() must
// never go backwards.
TEST(ipc_RingStress, MonitorSeesAtMostTheOneItemInFlight) {
  const std::uint64_t items = 400'000 / kStressScale;
  auto ring = std::make_unique<SpscRing<std::uint64_t, 64>>();
  std::atomic<std::uint64_t> taken{0};
  std::atomic<bool> stop{false};
  std::atomic<bool> timed_out{false};
  std::size_t max_size = 0;
  std::uint64_t pushed_went_back = 0;
  std::thread monitor([&] {
    std::uint64_t last_pushed = 0;
    Backoff backoff;  // three spinning threads on two cores: each must let the others run
    while (!stop.load(std::memory_order_relaxed)) {
      max_size = std::max(max_size, ring->size_approx());
      const std::uint64_t now = ring->pushed();
      pushed_went_back += now < last_pushed ? 1 : 0;
      last_pushed = now;
      backoff.pause();
    }
  });
  std::thread producer([&] {
    const Deadline deadline(kBudget);
    Backoff backoff;
    for (std::uint64_t seq = 0; seq < items && !timed_out; ++seq) {
      while (taken.load(std::memory_order_acquire) < seq) {
        if (deadline.expired()) {
          timed_out = true;
          return;
        }
        backoff.pause();
      }
      EXPECT_TRUE(ring->try_push(seq));
    }
  });
  const Deadline deadline(kBudget);
  std::uint64_t out_of_order = 0;
  Backoff backoff;
  for (std::uint64_t seq = 0; seq < items && !timed_out;) {
    std::uint64_t out = 0;
    if (ring->try_pop(out)) {
      out_of_order += out == seq ? 0 : 1;
      taken.store(++seq, std::memory_order_release);
    } else if (deadline.expired()) {
      timed_out = true;
    } else {
      backoff.pause();
    }
  }
  producer.join();
  stop = true;
  monitor.join();

  EXPECT_FALSE(timed_out) << "stress run exceeded its time limit";
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_LE(max_size, 1u) << "size_approx() reported more than the one item ever queued";
  EXPECT_EQ(pushed_went_back, 0u);
  EXPECT_EQ(ring->pushed(), items);
  EXPECT_EQ(ring->size_approx(), 0u);
}

}  // namespace
}  // namespace fsae::ipc
