#pragma once
// Running a unit's command line as systemd would, for the tests: the environment it adds
// (NOTIFY_SOCKET, WATCHDOG_USEC) on top of ours, output appended to a log, and waiting for the
// notifications that one process sends.
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "deploy/notify/notify_message.hpp"
#include "tests/deploy/notify_receiver.hpp"
#include "tests/deploy/unit_file.hpp"
#include "tests/safety/processes.hpp"

extern char** environ;

namespace fsae::deploy::test {

// argv[0] "/usr/bin/X" -> bin; "/etc/fsae-auto/F" -> FSAE_DEPLOY_DIR/etc/F.
inline std::vector<std::string> mapped_exec_start(const std::string& unit, const std::string& bin) {
  std::vector<std::string> argv = exec_start_argv(unit);
  argv.at(0) = bin;
  for (auto& a : argv) {
    const std::string etc = "/etc/fsae-auto/";
    if (a.rfind(etc, 0) == 0) a = std::string(FSAE_DEPLOY_DIR) + "/etc/" + a.substr(etc.size());
  }
  return argv;
}

inline safety::test::Child spawn_as_service(const std::vector<std::string>& args,
                                            const std::vector<std::string>& service_env,
                                            const std::string& log) {
  std::vector<std::string> env_text = service_env;
  for (char** e = environ; *e != nullptr; ++e) env_text.emplace_back(*e);
  std::vector<char*> envp, argv;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null_fd = ::open("/dev/null", O_RDONLY);
    ::dup2(null_fd, STDIN_FILENO);
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(out, STDERR_FILENO);
    ::execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  safety::test::Child c;
  c.pid = pid;
  return c;
}

// Reads notifications from `pid` until `count` of them carry `key`; fails after limit_ms.
inline bool saw_from(NotifyReceiver& rx, pid_t pid, const std::string& key, int count,
                     int limit_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(limit_ms);
  while (count > 0 && std::chrono::steady_clock::now() < deadline) {
    const auto got = rx.receive_blocking(100);
    if (!got || got->pid != pid) continue;
    for (const auto& [k, v] : parse_notify(got->text)) {
      if (k == key && v == "1") --count;
    }
  }
  return count <= 0;
}

}  // namespace fsae::deploy::test
