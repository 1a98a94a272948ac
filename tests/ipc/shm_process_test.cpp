// Two processes through shared memory: a forked child attaches by name (its own mapping, at
// another address) and talks to the parent through SpscRing and Seqlock, in both directions.
// The child's exit status and a report it stores in a Seqlock are checked by the parent.

#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdint>

#include "ipc/seqlock.hpp"
#include "ipc/shm_segment.hpp"
#include "ipc/spsc_ring.hpp"
#include "test_support.hpp"

namespace fsae::ipc {
namespace {

using test_support::Backoff;
using test_support::Child;
using test_support::Deadline;
using test_support::Item;
using test_support::item_valid;
using test_support::kStressScale;
using test_support::make_item;
using test_support::ShmNameGuard;

constexpr auto kBudget = std::chrono::seconds(60);
const std::uint64_t kItems = 1'000'000 / kStressScale;

// Child exit codes.
constexpr int kOk = 0;
constexpr int kOutOfOrder = 1;
constexpr int kCorrupt = 2;
constexpr int kTimedOut = 3;

struct Report {
  std::uint64_t items = 0;
  std::uint64_t refused = 0;
  std::uint64_t checksum_xor = 0;
};

struct Channel {
  static constexpr std::uint32_t kLayoutVersion = 1;
  SpscRing<Item, 256> ring;
  Seqlock<Report> report;  // written once by whoever produced, at the end
};

// Pushes n items, retrying when full. `peer_gone` stops it early if the consumer died.
template <typename PeerGone>
int produce(Channel& channel, std::uint64_t n, PeerGone peer_gone) {
  const Deadline deadline(kBudget);
  Report report;
  Backoff backoff;
  for (std::uint64_t seq = 0; seq < n; ++seq) {
    const Item item = make_item(seq);
    while (!channel.ring.try_push(item)) {
      if ((++report.refused & 0xfff) == 0 && (deadline.expired() || peer_gone())) {
        return kTimedOut;
      }
      backoff.pause();
    }
    report.checksum_xor ^= item.checksum;
  }
  report.items = n;
  channel.report.store(report);
  return kOk;
}

struct Consumed {
  int status = kOk;
  std::uint64_t received = 0;
  std::uint64_t checksum_xor = 0;
};

template <typename PeerGone>
Consumed consume(Channel& channel, std::uint64_t n, PeerGone peer_gone) {
  const Deadline deadline(kBudget);
  Consumed result;
  std::uint64_t misses = 0;
  Backoff backoff;
  while (result.received < n) {
    Item out;
    if (!channel.ring.try_pop(out)) {
      // The producer may have died: give up once it is gone and the ring is drained.
      if ((++misses & 0xfff) == 0 && (deadline.expired() || peer_gone())) {
        if (!channel.ring.try_pop(out)) {
          result.status = kTimedOut;
          return result;
        }
      } else {
        backoff.pause();
        continue;
      }
    }
    if (out.seq != result.received) {
      result.status = kOutOfOrder;
    }
    if (!item_valid(out) && result.status == kOk) {
      result.status = kCorrupt;
    }
    result.checksum_xor ^= out.checksum;
    ++result.received;
  }
  return result;
}

TEST(ipc_ShmProcess, ChildProducesParentConsumes) {
  const ShmNameGuard name("c2p");
  auto channel = ShmObject<Channel>::create(name.name());
  Child child([&] {
    auto attached = ShmObject<Channel>::attach(name.name(), std::chrono::seconds(5));
    return produce(*attached, kItems, [] { return false; });
  });
  ASSERT_TRUE(child.started());
  const Consumed consumed = consume(*channel, kItems, [&] { return child.exited(); });
  const auto child_result = child.wait(std::chrono::seconds(30));

  EXPECT_TRUE(child_result.ok()) << child_result.describe();
  EXPECT_EQ(consumed.status, kOk);
  EXPECT_EQ(consumed.received, kItems);
  Report report;
  ASSERT_TRUE(channel->report.try_load(report)) << "the child never stored its report";
  EXPECT_EQ(report.items, kItems);
  EXPECT_EQ(report.checksum_xor, consumed.checksum_xor);
  EXPECT_EQ(channel->ring.drops(), report.refused) << "drops seen across the process boundary";
}

TEST(ipc_ShmProcess, ParentProducesChildConsumes) {
  const ShmNameGuard name("p2c");
  auto channel = ShmObject<Channel>::create(name.name());
  Child child([&] {
    auto attached = ShmObject<Channel>::attach(name.name(), std::chrono::seconds(5));
    const Consumed consumed = consume(*attached, kItems, [] { return false; });
    // The parent stores its report only after its last push, so wait for it (bounded).
    const Deadline deadline(std::chrono::seconds(10));
    Report report;
    while (!attached->report.try_load(report)) {
      if (deadline.expired()) {
        return kTimedOut;
      }
    }
    if (consumed.status != kOk) {
      return consumed.status;
    }
    return report.checksum_xor == consumed.checksum_xor ? kOk : kCorrupt;
  });
  ASSERT_TRUE(child.started());
  const int produced = produce(*channel, kItems, [&] { return child.exited(); });
  const auto child_result = child.wait(std::chrono::seconds(30));

  EXPECT_EQ(produced, kOk);
  EXPECT_TRUE(child_result.ok()) << child_result.describe()
                                 << " (1 out of order, 2 corrupt, 3 timed out)";
}

struct WideCell {
  static constexpr std::uint32_t kLayoutVersion = 1;
  struct Wide {
    std::uint64_t words[16];
  };
  Seqlock<Wide> cell;
};

TEST(ipc_ShmProcess, SeqlockReaderInParentNeverSeesATornCopyFromTheChildWriter) {
  const ShmNameGuard name("seqlock");
  auto shared = ShmObject<WideCell>::create(name.name());
  const std::uint64_t stores = 1'000'000 / kStressScale;
  Child writer([&] {
    auto attached = ShmObject<WideCell>::attach(name.name(), std::chrono::seconds(5));
    WideCell::Wide value{};
    for (std::uint64_t c = 1; c <= stores; ++c) {
      for (auto& word : value.words) {
        word = c;
      }
      attached->cell.store(value);
      cpu_relax();
    }
    return kOk;
  });
  ASSERT_TRUE(writer.started());

  std::uint64_t loads_ok = 0, torn = 0, mismatched = 0, backwards = 0, last = 0;
  const Deadline deadline(kBudget);
  Backoff refused_backoff;  // a refused load: the writer is mid-store, perhaps off its core
  while (last < stores && !deadline.expired()) {
    WideCell::Wide out{};
    std::uint64_t sequence = 0;
    if (!shared->cell.try_load(out, sequence)) {
      if (writer.exited() && shared->cell.sequence() < 2 * stores) {
        break;  // writer died
      }
      refused_backoff.pause();
      continue;
    }
    ++loads_ok;
    for (std::uint64_t word : out.words) {
      torn += word != out.words[0] ? 1 : 0;
    }
    mismatched += out.words[0] != sequence / 2 ? 1 : 0;
    backwards += out.words[0] < last ? 1 : 0;
    last = out.words[0];
  }
  const auto writer_result = writer.wait(std::chrono::seconds(30));
  EXPECT_TRUE(writer_result.ok()) << writer_result.describe();
  EXPECT_EQ(last, stores) << "the reader must end on the writer's final value";
  EXPECT_GT(loads_ok, 0u);
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(mismatched, 0u);
  EXPECT_EQ(backwards, 0u);
}

TEST(ipc_ShmProcess, WriterKilledMidStoreLeavesAnOddSequenceThatReadersDetect) {
  const ShmNameGuard name("dead");
  auto shared = ShmObject<Channel>::create(name.name());
  Child writer([&] {
    auto attached = ShmObject<Channel>::attach(name.name(), std::chrono::seconds(5));
    attached->report.store(Report{1, 2, 3});
    // Begin a second store and die before finishing it (the timing a real crash would need
    // cannot be arranged, so the first half of a store is done by hand).
    test::SeqlockAccess::set_sequence(attached->report, 3);
    (void)::raise(SIGKILL);
    return kOk;
  });
  ASSERT_TRUE(writer.started());
  const auto writer_result = writer.wait(std::chrono::seconds(30));
  EXPECT_EQ(writer_result.signal, SIGKILL) << writer_result.describe();

  Report out{9, 9, 9};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(shared->report.try_load(out));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
  EXPECT_EQ(shared->report.sequence(), 3u);
  EXPECT_EQ(out.items, 9u);

  // A replacement writer (here the parent) recovers the cell.
  shared->report.store(Report{4, 5, 6});
  ASSERT_TRUE(shared->report.try_load(out));
  EXPECT_EQ(out.items, 4u);
}

}  // namespace
}  // namespace fsae::ipc
