#pragma once
// Runs a shell command line to its end (popen) and keeps what it printed: for the tests of
// command-line tools, where the exit code and the text are the contract. Blocking.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace fsae::test {

struct ShellRun {
  int exit_code = -1;  // -1: it could not start, or a signal ended it
  std::string output;  // what the command line sent to stdout (redirect 2>&1 for stderr too)
};

inline ShellRun shell_run_blocking(const std::string& command_line) {
  ShellRun r;
  FILE* p = popen(command_line.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) r.output += buf.data();
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace fsae::test
