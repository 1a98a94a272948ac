#pragma once
// Child processes for the safety process tests and the fault-injection harness (no gtest
// here): spawn a binary with its output in a log, a control-heartbeat stand-in, waiting.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "ipc/shm_segment.hpp"
#include "msg/safety_records.hpp"
#include "msg/safety_segment.hpp"
#include "rt/clock.hpp"
#include "safety/link/udp_socket.hpp"

namespace fsae::safety::test {

inline int free_udp_port() {
  UdpSocket s{"127.0.0.1", 0};
  return s.port();
}

struct Child {
  pid_t pid = -1;
  int stdin_fd = -1;
  void signal(int sig) const {
    if (pid > 0) ::kill(pid, sig);
  }
  int wait_exit() {
    int status = 0;
    if (pid <= 0 || ::waitpid(pid, &status, 0) != pid) return -1;
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  void kill_and_reap() {
    if (stdin_fd >= 0) ::close(stdin_fd);
    stdin_fd = -1;
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
      pid = -1;
    }
  }
  [[nodiscard]] bool type(const std::string& keys) const {
    return ::write(stdin_fd, keys.data(), keys.size()) == static_cast<ssize_t>(keys.size());
  }
};

// Starts argv[0] with stdout/stderr appended to `log`; with_stdin gives it a pipe.
inline Child spawn(const std::vector<std::string>& args, const std::string& log,
                   bool with_stdin = false) {
  int pipe_fds[2] = {-1, -1};
  // Close-on-exec, so only this child holds its pipe (dup2 clears the flag on its stdin).
  if (with_stdin && ::pipe2(pipe_fds, O_CLOEXEC) != 0) return {};
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Killed with the rig that started it, however the rig ends (a test runner's timeout, a
    // stopped mission): a leftover car would disturb whatever runs next. Spawned from the main
    // thread, whose end is the process's; the check covers a parent gone before the prctl.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) _exit(127);
    if (with_stdin) {
      ::dup2(pipe_fds[0], STDIN_FILENO);
      ::close(pipe_fds[1]);
    } else {
      const int null_fd = ::open("/dev/null", O_RDONLY);
      ::dup2(null_fd, STDIN_FILENO);
    }
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(out, STDERR_FILENO);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    _exit(127);
  }
  Child c;
  c.pid = pid;
  if (with_stdin) {
    ::close(pipe_fds[0]);
    c.stdin_fd = pipe_fds[1];
  }
  return c;
}

// Who writes the control heartbeat: the control loop's stand-in
// (tests/safety/control_standin.cpp, which can also freeze its counter on SIGUSR1) or the real
// fsae-control, whose loop (1 kHz, SCHED_FIFO 80 by default) writes it. Exec'd rather than
// forked alone: a process with threads may fork only to exec.
enum class ControlWriter { standin, fsae_control };

inline Child spawn_control(ControlWriter writer, const std::string& bin,
                           const std::string& shm_name, const std::string& log) {
  if (writer == ControlWriter::standin) return spawn({bin, shm_name}, log);
  return spawn(
      {bin, "--loop-only", "--rate-hz", "1000", "--duration-s", "86400", "--safety-shm", shm_name},
      log);
}

template <class Pred>
bool wait_until(Pred pred, std::chrono::milliseconds limit = std::chrono::milliseconds(3000)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

}  // namespace fsae::safety::test
