#pragma once
// CLOCK_MONOTONIC as int64 nanoseconds, the one time type of the project's step functions.

#include <time.h>

#include <cerrno>
#include <cstdint>

namespace fsae::rt {

inline constexpr std::int64_t kNsPerSec = 1'000'000'000;

// Reads CLOCK_MONOTONIC through the vDSO: no syscall, safe in the loop.
[[nodiscard]] inline std::int64_t monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerSec + ts.tv_nsec;
}

// Blocks until the absolute CLOCK_MONOTONIC time `deadline_ns` (cyclictest's method: absolute
// deadlines do not drift). Retries on signals. This is the loop's one sleeping call.
inline void sleep_until_ns_blocking(std::int64_t deadline_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / kNsPerSec);
  ts.tv_nsec = static_cast<long>(deadline_ns % kNsPerSec);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace fsae::rt
