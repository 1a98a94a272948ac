// Single-thread semantics of SpscRing: FIFO order, full/empty boundaries, drop counting and
// wrap-around. Limits are written out again here, independently of the code (style.md §11).
// Suite names start with "ipc_" so that `ctest -R ipc` selects them.

#include "ipc/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <deque>
#include <random>

#include "test_support.hpp"

namespace fsae::ipc {
namespace {

using test_support::Item;
using test_support::item_valid;
using test_support::make_item;

// The shared-memory layout is a contract between processes: these fail when it changes, as a
// reminder to bump kLayoutVersion.
static_assert(std::is_standard_layout_v<SpscRing<std::uint64_t, 8>>);
static_assert(std::is_trivially_destructible_v<SpscRing<std::uint64_t, 8>>);
static_assert(alignof(SpscRing<std::uint64_t, 8>) == 128);
// producer line + consumer line + drops line + 8 slots of stamp and item (16 bytes each).
static_assert(sizeof(SpscRing<std::uint64_t, 8>) == std::size_t{4} * 128);
// A 64-byte item and its stamp outgrow a line, so each slot is padded to a whole line.
static_assert(sizeof(SpscRing<Item, 64>) == std::size_t{3} * 128 + std::size_t{64} * 128);
// A 24-byte slot is aligned to 32 bytes so that none straddles a line.
static_assert(sizeof(SpscRing<std::array<std::uint64_t, 2>, 8>) == std::size_t{3} * 128 + 8 * 32);
static_assert(SpscRing<std::uint64_t, 8>::capacity() == 8);

TEST(ipc_SpscRing, StartsEmpty) {
  SpscRing<std::uint64_t, 8> ring;
  std::uint64_t out = 42;
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(out, 42u) << "a failed pop must leave the output untouched";
  EXPECT_EQ(ring.size_approx(), 0u);
  EXPECT_EQ(ring.drops(), 0u);
  EXPECT_EQ(ring.pushed(), 0u);
}

TEST(ipc_SpscRing, PopsInPushOrder) {
  SpscRing<std::uint64_t, 8> ring;
  ASSERT_TRUE(ring.try_push(10));
  ASSERT_TRUE(ring.try_push(11));
  ASSERT_TRUE(ring.try_push(12));
  EXPECT_EQ(ring.size_approx(), 3u);
  std::uint64_t out = 0;
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 10u);
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 11u);
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 12u);
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(ring.size_approx(), 0u);
}

TEST(ipc_SpscRing, ExactlyCapacityItemsFitAndTheNextPushIsRefusedAndCounted) {
  SpscRing<std::uint64_t, 8> ring;
  for (std::uint64_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(ring.try_push(i)) << "push " << i << " of 8 must fit";
  }
  EXPECT_EQ(ring.size_approx(), 8u);
  EXPECT_EQ(ring.drops(), 0u);
  EXPECT_FALSE(ring.try_push(100)) << "the 9th push into a ring of 8 must be refused";
  EXPECT_EQ(ring.drops(), 1u);
  EXPECT_FALSE(ring.try_push(101));
  EXPECT_EQ(ring.drops(), 2u);
  EXPECT_EQ(ring.size_approx(), 8u);

  // One pop frees exactly one slot.
  std::uint64_t out = 0;
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 0u);
  EXPECT_TRUE(ring.try_push(8));
  EXPECT_FALSE(ring.try_push(102));
  EXPECT_EQ(ring.drops(), 3u);

  // The newest (refused) items were dropped, the queued ones kept: 1..8, nothing of 100..102.
  for (std::uint64_t expected = 1; expected <= 8; ++expected) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, expected);
  }
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(ring.pushed(), 9u);
}

TEST(ipc_SpscRing, CapacityOneHoldsOneItem) {
  SpscRing<std::uint64_t, 1> ring;
  EXPECT_TRUE(ring.try_push(1));
  EXPECT_FALSE(ring.try_push(2));
  std::uint64_t out = 0;
  EXPECT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 1u);
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_TRUE(ring.try_push(3));
  EXPECT_EQ(ring.drops(), 1u);
}

TEST(ipc_SpscRing, WrapsAroundManyTimesAtEveryFillLevel) {
  SpscRing<std::uint64_t, 4> ring;
  std::uint64_t next_push = 0;
  std::uint64_t next_pop = 0;
  // 40000 rounds of 1..4 items: ~25000 trips around a ring of 4, the cached indices being
  // refreshed from every possible offset.
  for (int round = 0; round < 40000; ++round) {
    const int batch = 1 + round % 4;
    for (int i = 0; i < batch; ++i) {
      ASSERT_TRUE(ring.try_push(next_push++)) << "round " << round;
    }
    ASSERT_EQ(ring.size_approx(), static_cast<std::size_t>(batch));
    for (int i = 0; i < batch; ++i) {
      std::uint64_t out = 0;
      ASSERT_TRUE(ring.try_pop(out)) << "round " << round;
      ASSERT_EQ(out, next_pop++);
    }
  }
  EXPECT_EQ(next_push, 100000u);
  EXPECT_EQ(ring.pushed(), 100000u);
  EXPECT_EQ(ring.drops(), 0u);
}

// Random push/pop mix compared against a std::deque limited to 16: every full and empty
// boundary is crossed thousands of times at random ring offsets.
TEST(ipc_SpscRing, MatchesABoundedDequeModelUnderRandomOperations) {
  SpscRing<Item, 16> ring;
  std::deque<std::uint64_t> model;
  std::mt19937_64 rng(20261214);
  std::uint64_t next = 0;
  std::uint64_t model_drops = 0;
  for (int op = 0; op < 200000; ++op) {
    if (rng() % 2 == 0) {
      const bool pushed = ring.try_push(make_item(next));
      ASSERT_EQ(pushed, model.size() < 16) << "op " << op;
      if (pushed) {
        model.push_back(next);
      } else {
        ++model_drops;
      }
      ++next;
    } else {
      Item out;
      const bool popped = ring.try_pop(out);
      ASSERT_EQ(popped, !model.empty()) << "op " << op;
      if (popped) {
        ASSERT_EQ(out.seq, model.front());
        ASSERT_TRUE(item_valid(out));
        model.pop_front();
      }
    }
    ASSERT_EQ(ring.size_approx(), model.size());
  }
  EXPECT_EQ(ring.drops(), model_drops);
  EXPECT_GT(model_drops, 0u) << "the random walk should have hit the full boundary";
}

TEST(ipc_SpscRing, CopiesWholeSixtyFourByteItems) {
  SpscRing<Item, 64> ring;
  for (std::uint64_t i = 0; i < 64; ++i) {
    ASSERT_TRUE(ring.try_push(make_item(i)));
  }
  for (std::uint64_t i = 0; i < 64; ++i) {
    Item out;
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out.seq, i);
    EXPECT_TRUE(item_valid(out));
  }
}

TEST(ipc_SpscRing, PushWithFillsTheSlotInPlaceAndIsNotCalledWhenFull) {
  SpscRing<std::uint64_t, 2> ring;
  int calls = 0;
  auto fill_with = [&](std::uint64_t v) {
    return [&calls, v](std::uint64_t& slot) noexcept {
      ++calls;
      slot = v;
    };
  };
  EXPECT_TRUE(ring.try_push_with(fill_with(7)));
  EXPECT_TRUE(ring.try_push_with(fill_with(8)));
  EXPECT_FALSE(ring.try_push_with(fill_with(9)));
  EXPECT_EQ(calls, 2) << "a full ring must not hand out a slot still queued";
  EXPECT_EQ(ring.drops(), 1U);
  std::uint64_t out = 0;
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 7U);
  EXPECT_TRUE(ring.try_push_with(fill_with(10)));
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 8U);
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 10U);
}

}  // namespace
}  // namespace fsae::ipc
