#pragma once
// A one-way wake-up from the RT loop to a device thread (the low-level writer): the loop calls
// notify_rt() after pushing into the ring, the thread sleeps in wait_until_blocking() until a
// notify or its own deadline. A futex on a sequence word: the loop never blocks and makes a
// system call (FUTEX_WAKE, which never sleeps) only while the thread is actually waiting, so
// the writer sends a command as soon as it is ready instead of at its next period boundary.

#include <linux/futex.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>

namespace fsae::drivers {

class WakeSignal {
 public:
  // RT: never blocks. Sequentially consistent with the waiter's increment of waiters_, so a
  // waiter that registered before this load is always woken (Dekker's pairing).
  void notify_rt() noexcept {
    sequence_.fetch_add(1);
    if (waiters_.load() != 0) {
      (void)::syscall(SYS_futex, &sequence_, FUTEX_WAKE_PRIVATE, 1, nullptr, nullptr, 0);
    }
  }

  // The sequence now: pass it to wait_until_blocking() so a notify in between is not missed.
  [[nodiscard]] std::uint32_t sequence() const noexcept { return sequence_.load(); }

  // Blocking: sleeps until the sequence differs from `seen` or CLOCK_MONOTONIC reaches
  // deadline_ns. Returns true when woken by a notify (or one was already pending).
  bool wait_until_blocking(std::uint32_t seen, std::int64_t deadline_ns) noexcept {
    waiters_.fetch_add(1);
    if (sequence_.load() == seen) {
      timespec abs{};
      abs.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
      abs.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
      // FUTEX_WAIT_BITSET takes an absolute CLOCK_MONOTONIC deadline (no drift on retries).
      (void)::syscall(SYS_futex, &sequence_, FUTEX_WAIT_BITSET_PRIVATE, seen, &abs, nullptr,
                      FUTEX_BITSET_MATCH_ANY);
    }
    waiters_.fetch_sub(1);
    return sequence_.load() != seen;
  }

 private:
  static_assert(sizeof(std::atomic<std::uint32_t>) == 4, "a futex is a 32-bit word");
  std::atomic<std::uint32_t> sequence_{0};
  std::atomic<std::uint32_t> waiters_{0};
};

}  // namespace fsae::drivers
