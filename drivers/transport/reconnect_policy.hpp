#pragma once
// When to try a link again after it failed: exponential back-off between a minimum and a
// maximum, reset by a success. Pure, time passed in (style.md §2), so tests script it exactly.

#include <algorithm>
#include <cstdint>

namespace fsae::drivers {

struct BackoffParams {
  std::int64_t min_ns = 100'000'000;    // first retry after 0.1 s
  std::int64_t max_ns = 5'000'000'000;  // never wait more than 5 s
};

class ReconnectPolicy {
 public:
  explicit ReconnectPolicy(const BackoffParams& params)
      : params_(params), delay_ns_(params.min_ns) {}

  // A failed open or a lost link at now_ns: the next attempt waits the current delay, and the
  // delay after that doubles (capped).
  void on_failure(std::int64_t now_ns) noexcept {
    next_attempt_ns_ = now_ns + delay_ns_;
    delay_ns_ = std::min(delay_ns_ * 2, params_.max_ns);
  }
  // A successful open: the next failure retries after the minimum delay again.
  void on_success() noexcept {
    delay_ns_ = params_.min_ns;
    next_attempt_ns_ = 0;
  }
  [[nodiscard]] bool may_attempt(std::int64_t now_ns) const noexcept {
    return now_ns >= next_attempt_ns_;
  }
  [[nodiscard]] std::int64_t next_attempt_ns() const noexcept { return next_attempt_ns_; }
  [[nodiscard]] std::int64_t current_delay_ns() const noexcept { return delay_ns_; }

 private:
  BackoffParams params_;
  std::int64_t delay_ns_;
  std::int64_t next_attempt_ns_ = 0;
};

}  // namespace fsae::drivers
