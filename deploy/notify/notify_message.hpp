#pragma once
// The sd_notify(3) protocol without libsystemd: pure builders and parsers (no I/O), so the
// service manager's side of every message is testable. A notification is one datagram of
// newline-separated KEY=VALUE assignments sent to the socket named by $NOTIFY_SOCKET.

#include <sys/socket.h>
#include <sys/un.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fsae::deploy {

struct NotifyMessage {
  bool ready = false;     // READY=1: start-up is complete (Type=notify units wait for it)
  bool watchdog = false;  // WATCHDOG=1: the keep-alive ping for WatchdogSec=
  bool stopping = false;  // STOPPING=1: shutdown has begun
  std::string status;     // STATUS=...: one free-text line for `systemctl status` ("" = none)
};

[[nodiscard]] inline NotifyMessage ready_message(std::string status) {
  NotifyMessage m;
  m.ready = true;
  m.status = std::move(status);
  return m;
}
[[nodiscard]] inline NotifyMessage watchdog_message() {
  NotifyMessage m;
  m.watchdog = true;
  return m;
}
[[nodiscard]] inline NotifyMessage stopping_message() {
  NotifyMessage m;
  m.stopping = true;
  return m;
}

// "READY=1\nSTATUS=devices up\n". Throws std::invalid_argument for a status with a newline
// (it would start a new assignment) or a message that sets nothing.
[[nodiscard]] std::string format_notify(const NotifyMessage& message);

// The assignments of one datagram, in order. Throws std::invalid_argument naming the first
// line that is not KEY=VALUE.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> parse_notify(std::string_view text);

struct NotifyAddress {
  sockaddr_un addr{};
  socklen_t length = 0;
};

// $NOTIFY_SOCKET as systemd sets it: an absolute path, or "@name" for the abstract namespace.
// Throws std::invalid_argument naming what is wrong (empty, relative, too long).
[[nodiscard]] NotifyAddress parse_notify_socket(std::string_view value);

// The ping interval for $WATCHDOG_USEC / $WATCHDOG_PID, as sd_watchdog_enabled(3) reads them:
// 0 when no watchdog is asked of this process (unset, or the PID is another process's), else
// half the timeout, the margin systemd.service(5) recommends. Throws std::invalid_argument for
// a value that is not a positive integer.
[[nodiscard]] std::int64_t watchdog_ping_interval_ns(const char* watchdog_usec,
                                                     const char* watchdog_pid, long self_pid);

}  // namespace fsae::deploy
