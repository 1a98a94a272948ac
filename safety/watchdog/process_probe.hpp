#pragma once
// Tells a dead control process from a stopped one (SIGSTOP, a debugger) and from one that runs:
// kill(pid, 0) for existence, then the state letter of /proc/PID/stat. The stat file stays
// open while the pid is unchanged, so a probe is two non-sleeping syscalls (kill, pread) and
// no allocation; opening it for a new pid is the only open(), once per control start. The
// process start time from the same file catches a pid reused by another process.

#include <sys/types.h>

#include <cstdint>

#include "safety/supervisor.hpp"

namespace fsae::safety {

// Parses the text of /proc/PID/stat: 'T'/'t' -> stopped, 'Z'/'X'/'x' -> dead, else running;
// start_time receives field 22 (clock ticks since boot). Unparseable -> unknown. Pure.
[[nodiscard]] ControlProcess parse_proc_stat(const char* text, std::size_t length,
                                             std::uint64_t& start_time) noexcept;

class ProcessProbe {
 public:
  ProcessProbe() = default;
  ~ProcessProbe();
  ProcessProbe(const ProcessProbe&) = delete;
  ProcessProbe& operator=(const ProcessProbe&) = delete;

  // pid <= 0 means "no pid published": unknown.
  [[nodiscard]] ControlProcess probe(pid_t pid) noexcept;

 private:
  void close_fd() noexcept;
  int fd_ = -1;
  pid_t pid_ = 0;
  std::uint64_t start_time_ = 0;
  char buf_[1024];
};

}  // namespace fsae::safety
