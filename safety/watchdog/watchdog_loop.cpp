#include "safety/watchdog/watchdog_loop.hpp"

#include <poll.h>

#include "rt/clock.hpp"

namespace fsae::safety {
namespace {

// Waits for a datagram or the release, whichever comes first; true if one may be waiting.
bool wait_for_datagram(int socket_fd, std::int64_t release_ns, std::int64_t now_ns) noexcept {
  const std::int64_t left_ns = release_ns - now_ns;
  timespec timeout{};
  timeout.tv_sec = static_cast<time_t>(left_ns / rt::kNsPerSec);
  timeout.tv_nsec = static_cast<long>(left_ns % rt::kNsPerSec);
  pollfd fd{socket_fd, POLLIN, 0};
  // EINTR and a timeout both return to the caller, which reads the clock again.
  return ::ppoll(&fd, 1, &timeout, nullptr) > 0;
}

}  // namespace

void run_watchdog_loop_blocking(Watchdog& watchdog, int socket_fd, rt::LoopAccounting& accounting,
                                std::int64_t first_release_ns,
                                const std::atomic<bool>& stop_requested) noexcept {
  std::int64_t release_ns = first_release_ns;
  while (!stop_requested.load(std::memory_order_relaxed)) {
    for (std::int64_t now_ns = rt::monotonic_now_ns(); now_ns < release_ns;
         now_ns = rt::monotonic_now_ns()) {
      if (!watchdog.receive_budget_left()) {
        rt::sleep_until_ns_blocking(release_ns);
      } else if (wait_for_datagram(socket_fd, release_ns, now_ns)) {
        // Stamped after the wake-up, so never before the datagram really arrived: the
        // timeout can only come late by the wake-up latency, never early.
        watchdog.receive(rt::monotonic_now_ns());
      }
    }
    const std::int64_t wake_ns = rt::monotonic_now_ns();
    watchdog.cycle(wake_ns);
    const std::int64_t end_ns = rt::monotonic_now_ns();
    release_ns = accounting.account(release_ns, wake_ns, end_ns).next_release_ns;
  }
}

}  // namespace fsae::safety
