// Single-thread semantics of Seqlock: never-written state, round trips, sequence numbering
// and the dead-writer (odd sequence) case.

#include "ipc/seqlock.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>

#include "test_support.hpp"

namespace fsae::ipc {
namespace {

struct Pose {
  double x_m = 0;
  double y_m = 0;
  double heading_rad = 0;
  std::int64_t stamp_ns = 0;
  bool operator==(const Pose&) const = default;
};

struct Odd13 {  // not a multiple of the 8-byte word: the tail word is partly padding
  std::array<unsigned char, 13> bytes{};
};

static_assert(std::is_standard_layout_v<Seqlock<Pose>>);
static_assert(sizeof(Seqlock<Pose>) == 128);   // 8-byte sequence + 4 words, one line
static_assert(sizeof(Seqlock<Odd13>) == 128);  // 13 bytes round up to 2 words
static_assert(alignof(Seqlock<Pose>) == 128);

TEST(ipc_Seqlock, NeverWrittenCellHasNoValue) {
  const Seqlock<Pose> cell;
  EXPECT_TRUE(cell.never_written());
  EXPECT_EQ(cell.sequence(), 0u);
  Pose out{1, 2, 3, 4};
  EXPECT_FALSE(cell.try_load(out));
  EXPECT_EQ(out, (Pose{1, 2, 3, 4})) << "a failed load must leave the output untouched";
}

TEST(ipc_Seqlock, LoadReturnsTheLatestStoreAndItsSequence) {
  Seqlock<Pose> cell;
  cell.store(Pose{1.5, -2.5, 0.25, 100});
  Pose out;
  std::uint64_t sequence = 0;
  ASSERT_TRUE(cell.try_load(out, sequence));
  EXPECT_EQ(out, (Pose{1.5, -2.5, 0.25, 100}));
  EXPECT_EQ(sequence, 2u);
  EXPECT_FALSE(cell.never_written());

  cell.store(Pose{3, 4, 5, 200});
  ASSERT_TRUE(cell.try_load(out, sequence));
  EXPECT_EQ(out, (Pose{3, 4, 5, 200}));
  EXPECT_EQ(sequence, 4u) << "two completed stores";
  EXPECT_EQ(cell.sequence(), 4u);
}

TEST(ipc_Seqlock, CopiesPayloadsThatAreNotWholeWords) {
  Seqlock<Odd13> cell;
  Odd13 in;
  for (unsigned char i = 0; i < 13; ++i) {
    in.bytes[i] = static_cast<unsigned char>(0xA0 + i);
  }
  cell.store(in);
  Odd13 out;
  ASSERT_TRUE(cell.try_load(out));
  EXPECT_EQ(std::memcmp(in.bytes.data(), out.bytes.data(), 13), 0);
}

TEST(ipc_Seqlock, DeadWriterLeavesAnOddSequenceAndLoadsGiveUpInBoundedTime) {
  Seqlock<Pose> cell;
  cell.store(Pose{1, 1, 1, 1});  // sequence 2
  // The writer began its second store (sequence 3) and died before finishing it.
  test::SeqlockAccess::set_sequence(cell, 3);

  Pose out{9, 9, 9, 9};
  std::uint64_t sequence = 0;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(cell.try_load(out));
  EXPECT_FALSE(cell.try_load(out, sequence, 1));
  EXPECT_FALSE(cell.try_load(out, sequence, 10000));
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_LT(elapsed, std::chrono::milliseconds(100)) << "try_load must never spin for long";
  EXPECT_EQ(out, (Pose{9, 9, 9, 9}));
  EXPECT_FALSE(cell.never_written()) << "an odd sequence is 'written, in progress', not empty";
  EXPECT_EQ(cell.sequence() % 2, 1u);

  // A restarted writer moves the sequence forward to the next odd/even pair (5, 6), so readers
  // that remember sequence 2 still see progress, and loads work again.
  cell.store(Pose{2, 2, 2, 2});
  ASSERT_TRUE(cell.try_load(out, sequence));
  EXPECT_EQ(out, (Pose{2, 2, 2, 2}));
  EXPECT_EQ(sequence, 6u);
}

TEST(ipc_Seqlock, ZeroAttemptsNeverReadsEvenAHealthyCell) {
  Seqlock<Pose> cell;
  cell.store(Pose{1, 2, 3, 4});
  Pose out;
  std::uint64_t sequence = 0;
  EXPECT_FALSE(cell.try_load(out, sequence, 0));
  EXPECT_TRUE(cell.try_load(out, sequence, 1));
}

}  // namespace
}  // namespace fsae::ipc
