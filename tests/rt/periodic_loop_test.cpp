// The real loop on the real clock. Latency is only recorded here, never asserted: this VM's
// worst cases are milliseconds. What is asserted holds on any kernel: cycle counts, phase,
// missed deadlines under a load longer than the period, and no heap calls or page faults.
#include "rt/periodic_loop.hpp"

#include <gtest/gtest.h>

#include "rt/alloc_guard.hpp"
#include "rt/rt_thread.hpp"
#include "tests/rt/build_flavour.hpp"

namespace fsae::rt {
namespace {

constexpr std::int64_t kPeriodNs = 1'000'000;  // 1 kHz

TEST(PeriodicLoop, RunsTheRequestedCyclesOnAbsoluteReleases) {
  LoopAccounting acc(kPeriodNs, 20'000);
  std::atomic<bool> stop{false};
  const std::int64_t first = monotonic_now_ns() + kPeriodNs;
  std::int64_t last_release = 0;
  std::int64_t overruns_before_last = 0;
  bool phase_kept = true;
  run_periodic_blocking(acc, first, 200, stop, [&](const CycleContext& c) {
    if ((c.release_ns - first) % kPeriodNs != 0) phase_kept = false;
    if (c.wake_ns < c.release_ns) phase_kept = false;  // never woken early
    last_release = c.release_ns;
    // Releases skipped up to here moved this one; the last cycle's own overrun (counted after
    // its work) moves nothing that follows.
    overruns_before_last = acc.counters().overruns;
  });
  EXPECT_EQ(acc.counters().cycles, 200);
  EXPECT_TRUE(phase_kept);
  // Skipped releases stretch the run but every cycle's release is on the grid.
  EXPECT_EQ(last_release, first + (199 + overruns_before_last) * kPeriodNs);
}

TEST(PeriodicLoop, WorkLongerThanThePeriodIsCountedNotBurst) {
  LoopAccounting acc(kPeriodNs, 20'000);
  std::atomic<bool> stop{false};
  std::int64_t previous_wake = 0;
  std::int64_t min_gap = INT64_MAX;
  run_periodic_blocking(acc, monotonic_now_ns() + kPeriodNs, 20, stop, [&](const CycleContext& c) {
    if (previous_wake != 0) min_gap = std::min(min_gap, c.wake_ns - previous_wake);
    previous_wake = c.wake_ns;
    while (monotonic_now_ns() - c.wake_ns < 1'500'000) {
    }  // 1.5 periods of work
  });
  EXPECT_EQ(acc.counters().deadline_misses, 20);
  EXPECT_GE(acc.counters().overruns, 20);
  // No catch-up burst: consecutive cycles are never closer than one period of work.
  EXPECT_GE(min_gap, 1'500'000);
}

TEST(PeriodicLoop, StopFlagEndsTheRun) {
  LoopAccounting acc(kPeriodNs, 1000);
  std::atomic<bool> stop{false};
  run_periodic_blocking(acc, monotonic_now_ns(), -1, stop, [&](const CycleContext& c) {
    if (c.cycle == 9) stop.store(true);
  });
  EXPECT_EQ(acc.counters().cycles, 10);
}

TEST(PeriodicLoop, NoHeapCallsOrPageFaultsAfterWarmup) {
  ASSERT_TRUE(alloc_counting_active());
  RtThreadConfig c;
  c.fifo_priority = 0;  // the property holds at any priority; keep the test polite
  HeapCalls heap;
  PageFaults faults;
  std::int64_t cycles = 0;
  RtThread t("loop-alloc", c, 512 * 1024, [&](const RtSetupReport&) {
    LoopAccounting acc(kPeriodNs, 20'000);
    std::atomic<bool> stop{false};
    HeapCalls heap0;
    PageFaults faults0;
    run_periodic_blocking(acc, monotonic_now_ns(), 600, stop, [&](const CycleContext& cc) {
      if (cc.cycle == 100) {  // 0.1 s of warm-up
        heap0 = thread_heap_calls();
        faults0 = thread_page_faults();
      }
    });
    heap = thread_heap_calls() - heap0;
    faults = thread_page_faults() - faults0;
    cycles = acc.counters().cycles;
  });
  t.join();
  EXPECT_EQ(cycles, 600);
  EXPECT_EQ(heap.total(), 0U);
  if (test::kPageFaultsMeaningful) {
    EXPECT_EQ(faults.total(), 0U);
  }
}

}  // namespace
}  // namespace fsae::rt
