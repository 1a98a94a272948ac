#include "deploy/notify/notifier.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <system_error>

#include "rt/clock.hpp"

namespace fsae::deploy {

Notifier Notifier::from_environment() {
  Notifier n;
  const char* socket_path = std::getenv("NOTIFY_SOCKET");
  if (socket_path == nullptr) return n;
  n.address_ = parse_notify_socket(socket_path);
  n.ping_interval_ns_ = watchdog_ping_interval_ns(std::getenv("WATCHDOG_USEC"),
                                                  std::getenv("WATCHDOG_PID"), ::getpid());
  n.fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (n.fd_ < 0) throw std::system_error(errno, std::generic_category(), "sd_notify socket");
  return n;
}

Notifier::Notifier(Notifier&& other) noexcept
    : fd_(other.fd_), address_(other.address_), ping_interval_ns_(other.ping_interval_ns_) {
  other.fd_ = -1;
}

Notifier::~Notifier() {
  if (fd_ >= 0) ::close(fd_);
}

bool Notifier::send_blocking(const NotifyMessage& message) const {
  if (fd_ < 0) return true;
  const std::string text = format_notify(message);
  const auto* to = reinterpret_cast<const sockaddr*>(&address_.addr);
  return ::sendto(fd_, text.data(), text.size(), MSG_NOSIGNAL, to, address_.length) ==
         static_cast<ssize_t>(text.size());
}

LivenessPinger::LivenessPinger(const Notifier& notifier, std::uint64_t clean_cycles, Probe probe) {
  const std::int64_t interval_ns = notifier.ping_interval_ns();
  if (!notifier.enabled() || interval_ns <= 0) return;
  thread_ = std::thread([this, &notifier, clean_cycles, interval_ns, sample_fn = std::move(probe)] {
    LoopLiveness liveness(clean_cycles);
    // Sampling at half the ping interval: a quarter of WatchdogSec= between samples.
    const std::int64_t sample_ns = interval_ns / 2;
    std::int64_t next_ns = rt::monotonic_now_ns();
    while (!stop_.load()) {
      const std::optional<LoopSample> sample = sample_fn();
      if (sample && liveness.earns_ping(*sample)) {
        if (notifier.send_blocking(watchdog_message())) ++pings_;
      }
      ++samples_;
      // After a stop (SIGSTOP, a suspended VM) sample on from now: no catch-up burst.
      next_ns = std::max(next_ns + sample_ns, rt::monotonic_now_ns());
      // Short sleeps so the destructor never waits a whole interval.
      while (!stop_.load() && rt::monotonic_now_ns() < next_ns) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  });
}

LivenessPinger::~LivenessPinger() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

}  // namespace fsae::deploy
