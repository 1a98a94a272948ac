// Seqlock torn-read test between threads: the writer stores structs whose every word equals a
// counter; readers check that every copy they accept has all words equal, that the counter
// matches the sequence number (store c has sequence 2c), and that neither goes backwards.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>

#include "ipc/seqlock.hpp"
#include "test_support.hpp"

namespace fsae::ipc {
namespace {

using test_support::Backoff;
using test_support::Deadline;
using test_support::kStressScale;

// 16 words: with the sequence, the cell spans two cache lines, so a torn copy is likely if
// the protocol were wrong (the lines can be seen in different states).
struct Wide {
  std::uint64_t words[16];
};

Wide wide_of(std::uint64_t counter) {
  Wide w{};
  for (auto& word : w.words) {
    word = counter;
  }
  return w;
}

struct ReaderTally {
  std::uint64_t loads_ok = 0;
  std::uint64_t loads_refused = 0;
  std::uint64_t torn = 0;        // words differ
  std::uint64_t mismatched = 0;  // counter != sequence / 2
  std::uint64_t backwards = 0;   // counter smaller than a previous one
};

void read_until(const Seqlock<Wide>& cell, const std::atomic<bool>& stop, ReaderTally& tally) {
  const Deadline deadline(std::chrono::seconds(60));
  std::uint64_t last = 0;
  Backoff refused_backoff;  // a refused load: the writer is mid-store, perhaps off its core
  while (!stop.load(std::memory_order_acquire) && !deadline.expired()) {
    Wide out{};
    std::uint64_t sequence = 0;
    if (!cell.try_load(out, sequence)) {
      ++tally.loads_refused;
      refused_backoff.pause();
      continue;
    }
    ++tally.loads_ok;
    for (std::uint64_t word : out.words) {
      if (word != out.words[0]) {
        ++tally.torn;
        break;
      }
    }
    if (out.words[0] != sequence / 2) {
      ++tally.mismatched;
    }
    if (out.words[0] < last) {
      ++tally.backwards;
    }
    last = out.words[0];
  }
}

TEST(ipc_SeqlockStress, ReadersNeverAcceptATornCopy) {
  const std::uint64_t stores = 2'000'000 / kStressScale;
  Seqlock<Wide> cell;
  std::atomic<bool> stop{false};
  ReaderTally main_tally;
  ReaderTally thread_tally;
  // Two readers and a writer on a 2-core machine: the writer is sometimes preempted mid-store,
  // which exercises the bounded give-up path as well.
  std::thread reader([&] { read_until(cell, stop, thread_tally); });
  std::thread writer([&] {
    for (std::uint64_t c = 1; c <= stores; ++c) {
      cell.store(wide_of(c));
      cpu_relax();  // a short gap, as a real writer has, so readers get windows
    }
    stop.store(true, std::memory_order_release);
  });
  read_until(cell, stop, main_tally);
  writer.join();
  reader.join();

  for (const ReaderTally* t : {&main_tally, &thread_tally}) {
    EXPECT_EQ(t->torn, 0u);
    EXPECT_EQ(t->mismatched, 0u);
    EXPECT_EQ(t->backwards, 0u);
  }
  EXPECT_GT(main_tally.loads_ok + thread_tally.loads_ok, 0u) << "the readers never got a copy";
  Wide last{};
  std::uint64_t sequence = 0;
  ASSERT_TRUE(cell.try_load(last, sequence));
  EXPECT_EQ(last.words[15], stores);
  EXPECT_EQ(sequence, 2 * stores);
  RecordProperty("loads_ok", static_cast<int>(main_tally.loads_ok + thread_tally.loads_ok));
  RecordProperty("loads_refused",
                 static_cast<int>(main_tally.loads_refused + thread_tally.loads_refused));
}

}  // namespace
}  // namespace fsae::ipc
