#include "rt/latency_histogram.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fsae::rt {

LatencyHistogram::LatencyHistogram(std::uint32_t bound_us)
    : bound_us_(bound_us), buckets_(static_cast<std::size_t>(bound_us) + 1U, 0U) {
  if (bound_us == 0) throw std::invalid_argument("LatencyHistogram: bound_us must be at least 1");
}

void LatencyHistogram::record_ns(std::int64_t value_ns) noexcept {
  const std::int64_t v = std::max<std::int64_t>(value_ns, 0);
  const auto bucket = static_cast<std::uint64_t>(v / 1000);
  const std::size_t index = bucket >= bound_us_ ? bound_us_ : static_cast<std::size_t>(bucket);
  ++buckets_[index];
  ++count_;
  sum_ns_ += static_cast<double>(v);
  min_ns_ = std::min(min_ns_, v);
  max_ns_ = std::max(max_ns_, v);
}

void LatencyHistogram::merge(const LatencyHistogram& other) {
  if (other.bound_us_ != bound_us_) {
    throw std::invalid_argument("LatencyHistogram::merge: bounds differ (" +
                                std::to_string(bound_us_) + " vs " +
                                std::to_string(other.bound_us_) + " us)");
  }
  for (std::size_t i = 0; i < buckets_.size(); ++i) buckets_[i] += other.buckets_[i];
  count_ += other.count_;
  sum_ns_ += other.sum_ns_;
  min_ns_ = std::min(min_ns_, other.min_ns_);
  max_ns_ = std::max(max_ns_, other.max_ns_);
}

void LatencyHistogram::add_bucket_count(std::uint32_t bucket_us, std::uint64_t count) {
  if (count == 0) return;
  const std::size_t index = bucket_us >= bound_us_ ? bound_us_ : bucket_us;
  buckets_[index] += count;
  count_ += count;
  // The bucket's midpoint is the best estimate of its samples for the mean.
  sum_ns_ += static_cast<double>(count) * (static_cast<double>(bucket_us) + 0.5) * 1000.0;
  const auto edge_ns = static_cast<std::int64_t>(bucket_us) * 1000;
  min_ns_ = std::min(min_ns_, edge_ns);
  max_ns_ = std::max(max_ns_, edge_ns);
}

void LatencyHistogram::set_exact_extremes_ns(std::int64_t min_ns, std::int64_t max_ns) {
  min_ns_ = min_ns;
  max_ns_ = max_ns;
}

double LatencyHistogram::percentile_us(double q) const noexcept {
  assert(q >= 0.0 && q <= 1.0 && "percentile fraction must be in [0, 1]");
  if (count_ == 0) return 0.0;
  // Rank of the q-th sample, 1-based: the smallest rank r with r >= q * count.
  const auto rank = std::max<std::uint64_t>(
      1U, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bound_us_; ++i) {
    seen += buckets_[i];
    if (seen >= rank) return static_cast<double>(i);
  }
  return static_cast<double>(max_ns_) / 1000.0;
}

LatencySummary LatencyHistogram::summary() const noexcept {
  LatencySummary s;
  s.count = count_;
  s.overflows = overflows();
  if (count_ == 0) return s;
  s.min_us = static_cast<double>(min_ns_) / 1000.0;
  s.max_us = static_cast<double>(max_ns_) / 1000.0;
  s.mean_us = sum_ns_ / static_cast<double>(count_) / 1000.0;
  s.p50_us = percentile_us(0.50);
  s.p99_us = percentile_us(0.99);
  s.p999_us = percentile_us(0.999);
  s.p9999_us = percentile_us(0.9999);
  return s;
}

void LatencyHistogram::reset() noexcept {
  std::fill(buckets_.begin(), buckets_.end(), 0U);
  count_ = 0;
  sum_ns_ = 0.0;
  min_ns_ = std::numeric_limits<std::int64_t>::max();
  max_ns_ = std::numeric_limits<std::int64_t>::min();
}

}  // namespace fsae::rt
