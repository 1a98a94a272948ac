#include "rt/latency_histogram.hpp"

#include <gtest/gtest.h>

namespace fsae::rt {
namespace {

TEST(LatencyHistogram, RejectsZeroBound) {
  EXPECT_THROW(LatencyHistogram(0), std::invalid_argument);
}

TEST(LatencyHistogram, BucketsAreOneMicrosecondWideAndTruncate) {
  LatencyHistogram h(10);
  h.record_ns(999);    // bucket 0
  h.record_ns(1000);   // bucket 1
  h.record_ns(1999);   // bucket 1
  h.record_ns(9999);   // bucket 9, the last regular one
  h.record_ns(10000);  // overflow: at the bound
  const auto b = h.buckets();
  ASSERT_EQ(b.size(), 11U);
  EXPECT_EQ(b[0], 1U);
  EXPECT_EQ(b[1], 2U);
  EXPECT_EQ(b[9], 1U);
  EXPECT_EQ(b[10], 1U);
  EXPECT_EQ(h.overflows(), 1U);
  EXPECT_EQ(h.count(), 5U);
}

TEST(LatencyHistogram, NegativeLatencyCountsAsZero) {
  LatencyHistogram h(10);
  h.record_ns(-5000);
  EXPECT_EQ(h.buckets()[0], 1U);
  EXPECT_DOUBLE_EQ(h.summary().min_us, 0.0);
}

TEST(LatencyHistogram, PercentilesFollowRanks) {
  LatencyHistogram h(1000);
  // 1000 samples: 990 at 5 us, 9 at 50 us, 1 at 500 us.
  for (int i = 0; i < 990; ++i) h.record_ns(5'000);
  for (int i = 0; i < 9; ++i) h.record_ns(50'000);
  h.record_ns(500'400);
  const LatencySummary s = h.summary();
  EXPECT_EQ(s.count, 1000U);
  EXPECT_DOUBLE_EQ(s.p50_us, 5.0);
  EXPECT_DOUBLE_EQ(s.p99_us, 5.0);    // rank 990 is still 5 us
  EXPECT_DOUBLE_EQ(s.p999_us, 50.0);  // rank 999
  EXPECT_DOUBLE_EQ(s.p9999_us, 500.0);
  EXPECT_DOUBLE_EQ(s.max_us, 500.4);  // exact, not bucketed
  EXPECT_DOUBLE_EQ(s.min_us, 5.0);
  EXPECT_NEAR(s.mean_us, (990 * 5.0 + 9 * 50.0 + 500.4) / 1000.0, 1e-9);
}

TEST(LatencyHistogram, OverflowedPercentileReportsMax) {
  LatencyHistogram h(100);
  h.record_ns(1'000);
  h.record_ns(250'000);  // beyond the 100 us bound
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), 250.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.5), 1.0);
}

TEST(LatencyHistogram, MergeAddsAndChecksBounds) {
  LatencyHistogram a(100);
  LatencyHistogram b(100);
  a.record_ns(2'000);
  b.record_ns(7'000);
  b.record_ns(9'000);
  a.merge(b);
  EXPECT_EQ(a.count(), 3U);
  EXPECT_DOUBLE_EQ(a.summary().max_us, 9.0);
  EXPECT_DOUBLE_EQ(a.summary().min_us, 2.0);
  LatencyHistogram c(50);
  EXPECT_THROW(a.merge(c), std::invalid_argument);
}

TEST(LatencyHistogram, ResetClearsEverything) {
  LatencyHistogram h(10);
  h.record_ns(3'000);
  h.reset();
  EXPECT_EQ(h.count(), 0U);
  EXPECT_EQ(h.summary().count, 0U);
  EXPECT_DOUBLE_EQ(h.summary().max_us, 0.0);
}

}  // namespace
}  // namespace fsae::rt
