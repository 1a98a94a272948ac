#include "rt/periodic_loop.hpp"

#include <stdexcept>

namespace fsae::rt {

LoopAccounting::LoopAccounting(std::int64_t period_ns, std::uint32_t histogram_bound_us)
    : period_ns_(period_ns), wake_latency_(histogram_bound_us), compute_time_(histogram_bound_us) {
  if (period_ns <= 0) throw std::invalid_argument("LoopAccounting: period_ns must be positive");
}

CyclePlan LoopAccounting::account(std::int64_t release_ns, std::int64_t wake_ns,
                                  std::int64_t end_ns) noexcept {
  const CyclePlan plan = plan_next_release(release_ns, end_ns, period_ns_);
  wake_latency_.record_ns(wake_ns - release_ns);
  compute_time_.record_ns(end_ns - wake_ns);
  ++counters_.cycles;
  if (plan.deadline_missed) ++counters_.deadline_misses;
  counters_.overruns += plan.skipped_releases;
  return plan;
}

void LoopAccounting::reset() noexcept {
  wake_latency_.reset();
  compute_time_.reset();
  counters_ = {};
}

}  // namespace fsae::rt
