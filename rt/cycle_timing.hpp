#pragma once
// The periodic loop's release arithmetic, kept apart from the clock so tests can script any
// timeline. Policy (ros2_control's "manage_overruns", see research/realtime.md §3.1): when work
// ends after the next release, that cycle is a deadline miss, and every release already in the
// past is skipped and counted as an overrun, so a late cycle never causes a catch-up burst.

#include <cstdint>

namespace fsae::rt {

struct CyclePlan {
  std::int64_t next_release_ns = 0;   // absolute CLOCK_MONOTONIC time of the next wake-up
  bool deadline_missed = false;       // the work ended after the release that followed it
  std::int64_t skipped_releases = 0;  // releases dropped because they were already in the past
};

// release_ns: this cycle's planned release; work_end_ns: when its work finished.
// Precondition: period_ns > 0.
[[nodiscard]] CyclePlan plan_next_release(std::int64_t release_ns, std::int64_t work_end_ns,
                                          std::int64_t period_ns) noexcept;

}  // namespace fsae::rt
