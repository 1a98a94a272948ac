#pragma once
// A latency histogram with 1 µs buckets up to a bound plus one overflow bucket, in the manner of
// cyclictest's -h option, so that our loop's figures and cyclictest's are computed the same way.
// The bucket array is allocated once at construction; record_ns() never allocates.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace fsae::rt {

struct LatencySummary {
  std::uint64_t count = 0;
  double min_us = 0.0;
  double mean_us = 0.0;
  double p50_us = 0.0;
  double p99_us = 0.0;
  double p999_us = 0.0;
  double p9999_us = 0.0;
  double max_us = 0.0;
  std::uint64_t overflows = 0;  // samples at or above the histogram bound
};

class LatencyHistogram {
 public:
  // bound_us: values of bound_us µs or more land in the overflow bucket.
  explicit LatencyHistogram(std::uint32_t bound_us);

  // Wait-free and allocation-free; negative values (a clock that woke early) count as 0.
  void record_ns(std::int64_t value_ns) noexcept;

  // Adds counts from a histogram of the same bound (e.g. several runs of one job).
  void merge(const LatencyHistogram& other);
  // Adds `count` samples to 1 µs bucket `bucket_us`; used when reading cyclictest's histfile.
  // min/max become bucket edges since the exact values are not in the file.
  void add_bucket_count(std::uint32_t bucket_us, std::uint64_t count);
  void set_exact_extremes_ns(std::int64_t min_ns, std::int64_t max_ns);

  // The value below which a fraction q of samples lie, as the lower edge of the 1 µs bucket that
  // holds the q-th sample (cyclictest's convention: integer µs). Overflowed samples give max.
  [[nodiscard]] double percentile_us(double q) const noexcept;
  [[nodiscard]] LatencySummary summary() const noexcept;

  [[nodiscard]] std::uint32_t bound_us() const noexcept { return bound_us_; }
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] std::uint64_t overflows() const noexcept { return buckets_.back(); }
  // Buckets 0..bound_us-1 are 1 µs wide; the last entry is the overflow bucket.
  [[nodiscard]] std::span<const std::uint64_t> buckets() const noexcept { return buckets_; }
  void reset() noexcept;

 private:
  std::uint32_t bound_us_;
  std::vector<std::uint64_t> buckets_;
  std::uint64_t count_ = 0;
  // A double holds integers exactly to 2^53 ns (104 days of summed latency): ample for any run.
  double sum_ns_ = 0.0;
  std::int64_t min_ns_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t max_ns_ = std::numeric_limits<std::int64_t>::min();
};

}  // namespace fsae::rt
