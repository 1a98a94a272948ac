#pragma once
// The sending side of sd_notify(3): one datagram socket to $NOTIFY_SOCKET, and a thread that
// turns a loop's progress into WATCHDOG=1 pings. Both make system calls, so neither is ever
// used from an RT thread: the RT loop only publishes its counters (a Seqlock cell it writes
// anyway), and the pinger reads them at normal priority.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "deploy/notify/loop_liveness.hpp"
#include "deploy/notify/notify_message.hpp"

namespace fsae::deploy {

class Notifier {
 public:
  // From $NOTIFY_SOCKET, $WATCHDOG_USEC and $WATCHDOG_PID. Without NOTIFY_SOCKET (not run by
  // systemd) every send is a no-op. Throws std::invalid_argument for a malformed variable and
  // std::system_error when the socket cannot be made.
  [[nodiscard]] static Notifier from_environment();
  Notifier() = default;
  Notifier(Notifier&& other) noexcept;
  Notifier& operator=(Notifier&&) = delete;
  Notifier(const Notifier&) = delete;
  ~Notifier();

  [[nodiscard]] bool enabled() const noexcept { return fd_ >= 0; }
  // 0 when no WatchdogSec= applies to this process.
  [[nodiscard]] std::int64_t ping_interval_ns() const noexcept { return ping_interval_ns_; }
  // One datagram. False when it could not be sent (systemd then sees nothing: never fatal).
  bool send_blocking(const NotifyMessage& message) const;

 private:
  int fd_ = -1;
  NotifyAddress address_{};
  std::int64_t ping_interval_ns_ = 0;
};

// Every ping_interval/2 reads a sample (nullopt: the loop's state is unreadable) and sends
// WATCHDOG=1 when LoopLiveness says it is earned. Does nothing when the notifier has no ping
// interval. The probe runs on this thread, never on the RT one. `notifier` must outlive it.
class LivenessPinger {
 public:
  using Probe = std::function<std::optional<LoopSample>()>;
  LivenessPinger(const Notifier& notifier, std::uint64_t clean_cycles, Probe probe);
  LivenessPinger(const LivenessPinger&) = delete;
  LivenessPinger& operator=(const LivenessPinger&) = delete;
  ~LivenessPinger();  // stops and joins

  [[nodiscard]] std::uint64_t pings() const noexcept { return pings_.load(); }
  [[nodiscard]] std::uint64_t samples() const noexcept { return samples_.load(); }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> pings_{0};
  std::atomic<std::uint64_t> samples_{0};
  std::thread thread_;
};

}  // namespace fsae::deploy
