#include "safety/watchdog/process_probe.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fsae::safety {

ControlProcess parse_proc_stat(const char* text, std::size_t length,
                               std::uint64_t& start_time) noexcept {
  // The command name (field 2) may hold spaces and parentheses: the state follows the last ')'.
  std::size_t close = length;
  for (std::size_t i = length; i > 0; --i) {
    if (text[i - 1] == ')') {
      close = i - 1;
      break;
    }
  }
  if (close + 3 >= length) return ControlProcess::unknown;
  const char state = text[close + 2];
  // Field 22 is the 20th space-separated field after the state (field 3).
  std::size_t i = close + 2;
  for (int field = 3; field < 22 && i < length; ++i) {
    if (text[i] == ' ') ++field;
  }
  std::uint64_t t = 0;
  bool digits = false;
  for (; i < length && text[i] >= '0' && text[i] <= '9'; ++i) {
    t = t * 10 + static_cast<std::uint64_t>(text[i] - '0');
    digits = true;
  }
  if (!digits) return ControlProcess::unknown;
  start_time = t;
  switch (state) {
    case 'T':
    case 't':
      return ControlProcess::stopped;
    case 'Z':
    case 'X':
    case 'x':
      return ControlProcess::dead;
    default:
      return ControlProcess::running;
  }
}

ProcessProbe::~ProcessProbe() {
  close_fd();
}

void ProcessProbe::close_fd() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  pid_ = 0;
  start_time_ = 0;
}

ControlProcess ProcessProbe::probe(pid_t pid) noexcept {
  if (pid <= 0) return ControlProcess::unknown;
  if (::kill(pid, 0) != 0 && errno == ESRCH) return ControlProcess::dead;
  bool fresh_fd = false;
  if (pid != pid_ || fd_ < 0) {
    close_fd();
    char path[32];
    std::snprintf(path, sizeof path, "/proc/%d/stat", static_cast<int>(pid));
    fd_ = ::open(path, O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) return errno == ENOENT ? ControlProcess::dead : ControlProcess::unknown;
    pid_ = pid;
    fresh_fd = true;
  }
  const ssize_t n = ::pread(fd_, buf_, sizeof buf_, 0);
  if (n <= 0) {
    // ESRCH from a stat file whose process has gone (the fd outlives it).
    const bool gone = n < 0 && errno == ESRCH;
    close_fd();
    return gone ? ControlProcess::dead : ControlProcess::unknown;
  }
  std::uint64_t start_time = 0;
  const ControlProcess state = parse_proc_stat(buf_, static_cast<std::size_t>(n), start_time);
  if (state == ControlProcess::unknown) return state;
  if (fresh_fd) {
    start_time_ = start_time;
  } else if (start_time != start_time_) {
    return ControlProcess::dead;  // the pid now belongs to another process
  }
  return state;
}

}  // namespace fsae::safety
