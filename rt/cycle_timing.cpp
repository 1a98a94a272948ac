#include "rt/cycle_timing.hpp"

#include <cassert>

namespace fsae::rt {

CyclePlan plan_next_release(std::int64_t release_ns, std::int64_t work_end_ns,
                            std::int64_t period_ns) noexcept {
  assert(period_ns > 0 && "period must be positive");
  CyclePlan plan;
  plan.next_release_ns = release_ns + period_ns;
  // Ending exactly at the next release still meets the deadline: the next cycle starts on time.
  if (work_end_ns <= plan.next_release_ns) return plan;
  plan.deadline_missed = true;
  const std::int64_t lag_ns = work_end_ns - plan.next_release_ns;
  // ceil(lag / period) releases lie in (next_release, work_end]; skip past all of them.
  plan.skipped_releases = (lag_ns + period_ns - 1) / period_ns;
  plan.next_release_ns += plan.skipped_releases * period_ns;
  return plan;
}

}  // namespace fsae::rt
