#include "deploy/notify/notify_message.hpp"

#include <charconv>
#include <cstring>
#include <stdexcept>

namespace fsae::deploy {

std::string format_notify(const NotifyMessage& message) {
  std::string out;
  if (message.ready) out += "READY=1\n";
  if (message.stopping) out += "STOPPING=1\n";
  if (message.watchdog) out += "WATCHDOG=1\n";
  if (!message.status.empty()) {
    if (message.status.find('\n') != std::string::npos) {
      throw std::invalid_argument("sd_notify STATUS must be one line, got '" + message.status +
                                  "'");
    }
    out += "STATUS=" + message.status + "\n";
  }
  if (out.empty()) throw std::invalid_argument("sd_notify message sets nothing");
  return out;
}

std::vector<std::pair<std::string, std::string>> parse_notify(std::string_view text) {
  std::vector<std::pair<std::string, std::string>> out;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (line.empty()) continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      throw std::invalid_argument("sd_notify line is not KEY=VALUE: '" + std::string(line) + "'");
    }
    out.emplace_back(std::string(line.substr(0, eq)), std::string(line.substr(eq + 1)));
  }
  return out;
}

NotifyAddress parse_notify_socket(std::string_view value) {
  NotifyAddress a;
  a.addr.sun_family = AF_UNIX;
  if (value.empty()) throw std::invalid_argument("NOTIFY_SOCKET is empty");
  if (value[0] != '/' && value[0] != '@') {
    throw std::invalid_argument("NOTIFY_SOCKET must be an absolute path or @name, got '" +
                                std::string(value) + "'");
  }
  // The abstract namespace has no terminating NUL, a path has one (unix(7)).
  const std::size_t needed = value[0] == '@' ? value.size() : value.size() + 1;
  if (needed > sizeof a.addr.sun_path) {
    throw std::invalid_argument("NOTIFY_SOCKET is longer than " +
                                std::to_string(sizeof a.addr.sun_path - 1) + " bytes");
  }
  std::memcpy(a.addr.sun_path, value.data(), value.size());
  if (value[0] == '@') a.addr.sun_path[0] = '\0';
  a.length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + needed);
  return a;
}

namespace {
long long positive_integer(const char* name, const char* text) {
  long long v = 0;
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, v);
  if (ec != std::errc{} || ptr != end || v <= 0) {
    throw std::invalid_argument(std::string(name) + " must be a positive integer, got '" + text +
                                "'");
  }
  return v;
}
}  // namespace

std::int64_t watchdog_ping_interval_ns(const char* watchdog_usec, const char* watchdog_pid,
                                       long self_pid) {
  if (watchdog_usec == nullptr) return 0;
  const long long usec = positive_integer("WATCHDOG_USEC", watchdog_usec);
  if (watchdog_pid != nullptr && positive_integer("WATCHDOG_PID", watchdog_pid) != self_pid) {
    return 0;
  }
  return static_cast<std::int64_t>(usec) * 1000 / 2;
}

}  // namespace fsae::deploy
