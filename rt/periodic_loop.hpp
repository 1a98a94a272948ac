#pragma once
// The fixed-rate loop: absolute clock_nanosleep on CLOCK_MONOTONIC, per-cycle wake-up latency
// (actual wake - planned release) and compute time into 1 µs histograms, deadline misses and
// skipped releases counted by plan_next_release(). Nothing here allocates after construction.

#include <atomic>
#include <cstdint>

#include "rt/clock.hpp"
#include "rt/cycle_timing.hpp"
#include "rt/latency_histogram.hpp"

namespace fsae::rt {

struct CycleContext {
  std::int64_t cycle = 0;       // 0-based index of this cycle
  std::int64_t release_ns = 0;  // planned release (absolute CLOCK_MONOTONIC)
  std::int64_t wake_ns = 0;     // when the thread actually woke
  std::int64_t period_ns = 0;
};

struct LoopCounters {
  std::int64_t cycles = 0;
  std::int64_t deadline_misses = 0;  // cycles whose work ended after the next release
  std::int64_t overruns = 0;         // releases skipped because they were already past
};

// The bookkeeping of one cycle, apart from the clock: tests feed it scripted timelines.
class LoopAccounting {
 public:
  LoopAccounting(std::int64_t period_ns, std::uint32_t histogram_bound_us);

  // Records a cycle released at release_ns that woke at wake_ns and finished at end_ns, and
  // returns when the next one is due.
  CyclePlan account(std::int64_t release_ns, std::int64_t wake_ns, std::int64_t end_ns) noexcept;

  // Clears statistics (e.g. at the end of warm-up) without reallocating.
  void reset() noexcept;

  [[nodiscard]] std::int64_t period_ns() const noexcept { return period_ns_; }
  [[nodiscard]] const LatencyHistogram& wake_latency() const noexcept { return wake_latency_; }
  [[nodiscard]] const LatencyHistogram& compute_time() const noexcept { return compute_time_; }
  [[nodiscard]] const LoopCounters& counters() const noexcept { return counters_; }

 private:
  std::int64_t period_ns_;
  LatencyHistogram wake_latency_;
  LatencyHistogram compute_time_;
  LoopCounters counters_;
};

// Runs `work(const CycleContext&)` once per release until `stop_requested` is set or
// `max_cycles` cycles have run (negative: no limit). Blocks the calling thread for the whole
// run; the only sleep is the absolute clock_nanosleep between cycles.
template <class Work>
void run_periodic_blocking(LoopAccounting& accounting, std::int64_t first_release_ns,
                           std::int64_t max_cycles, const std::atomic<bool>& stop_requested,
                           Work&& work) {
  std::int64_t release_ns = first_release_ns;
  for (std::int64_t cycle = 0; max_cycles < 0 || cycle < max_cycles; ++cycle) {
    if (stop_requested.load(std::memory_order_relaxed)) break;
    sleep_until_ns_blocking(release_ns);
    const std::int64_t wake_ns = monotonic_now_ns();
    work(CycleContext{cycle, release_ns, wake_ns, accounting.period_ns()});
    const std::int64_t end_ns = monotonic_now_ns();
    release_ns = accounting.account(release_ns, wake_ns, end_ns).next_release_ns;
  }
}

}  // namespace fsae::rt
