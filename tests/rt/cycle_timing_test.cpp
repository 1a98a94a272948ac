#include "rt/cycle_timing.hpp"

#include <gtest/gtest.h>

#include "rt/periodic_loop.hpp"

namespace fsae::rt {
namespace {

constexpr std::int64_t kPeriod = 1'000'000;  // 1 ms, written here independently of any config

TEST(PlanNextRelease, OnTimeWorkKeepsThePhase) {
  const CyclePlan p = plan_next_release(5 * kPeriod, 5 * kPeriod + 200'000, kPeriod);
  EXPECT_EQ(p.next_release_ns, 6 * kPeriod);
  EXPECT_FALSE(p.deadline_missed);
  EXPECT_EQ(p.skipped_releases, 0);
}

TEST(PlanNextRelease, EndingExactlyAtTheNextReleaseMeetsTheDeadline) {
  const CyclePlan p = plan_next_release(0, kPeriod, kPeriod);
  EXPECT_FALSE(p.deadline_missed);
  EXPECT_EQ(p.next_release_ns, kPeriod);
}

TEST(PlanNextRelease, OneNanosecondLateSkipsOneRelease) {
  const CyclePlan p = plan_next_release(0, kPeriod + 1, kPeriod);
  EXPECT_TRUE(p.deadline_missed);
  EXPECT_EQ(p.skipped_releases, 1);
  EXPECT_EQ(p.next_release_ns, 2 * kPeriod);
}

TEST(PlanNextRelease, LagOfWholePeriodsSkipsExactlyThoseReleases) {
  // Ends exactly on release 3: releases 1 and 2 are past, 3 is now and is the next wake.
  const CyclePlan p = plan_next_release(0, 3 * kPeriod, kPeriod);
  EXPECT_TRUE(p.deadline_missed);
  EXPECT_EQ(p.skipped_releases, 2);
  EXPECT_EQ(p.next_release_ns, 3 * kPeriod);
}

TEST(PlanNextRelease, NeverSchedulesInThePast) {
  for (std::int64_t end = 0; end < 10 * kPeriod; end += 37'123) {
    const CyclePlan p = plan_next_release(0, end, kPeriod);
    EXPECT_GE(p.next_release_ns, end);
    EXPECT_EQ(p.next_release_ns % kPeriod, 0) << "the phase must never drift";
    EXPECT_LT(p.next_release_ns - end, kPeriod + 1) << "no release may be skipped needlessly";
  }
}

TEST(LoopAccounting, ScriptedTimelineCountsMissesAndOverruns) {
  LoopAccounting acc(kPeriod, 10'000);
  std::int64_t release = 0;
  // Cycle 0: wakes 10 us late, works 100 us: fine.
  release = acc.account(release, release + 10'000, release + 110'000).next_release_ns;
  EXPECT_EQ(release, kPeriod);
  // Cycle 1: works 2.5 periods: a deadline miss skipping releases 2 and 3.
  release = acc.account(release, release + 5'000, release + 2 * kPeriod + 500'000).next_release_ns;
  EXPECT_EQ(release, 4 * kPeriod);
  // Cycle 2: fine again.
  release = acc.account(release, release + 1'000, release + 2'000).next_release_ns;
  EXPECT_EQ(release, 5 * kPeriod);

  EXPECT_EQ(acc.counters().cycles, 3);
  EXPECT_EQ(acc.counters().deadline_misses, 1);
  EXPECT_EQ(acc.counters().overruns, 2);
  const LatencySummary wake = acc.wake_latency().summary();
  EXPECT_DOUBLE_EQ(wake.max_us, 10.0);
  EXPECT_DOUBLE_EQ(wake.min_us, 1.0);
  EXPECT_DOUBLE_EQ(acc.compute_time().summary().max_us, 2495.0);

  acc.reset();
  EXPECT_EQ(acc.counters().cycles, 0);
  EXPECT_EQ(acc.wake_latency().count(), 0U);
}

TEST(LoopAccounting, RejectsNonPositivePeriod) {
  EXPECT_THROW(LoopAccounting(0, 100), std::invalid_argument);
}

}  // namespace
}  // namespace fsae::rt
