#pragma once
// A real run directory for the tests that read one (tests/replay, tests/mcap): fsae-sim +
// fsae-control with every device streaming, a map loaded (an offer and its map file), a spell
// in record mode while the simulated car is moved (operator commands and a saved recording in
// events.bin), idle again, then SIGTERM (so summary.json). About 10 s, five times that in a
// sanitized build.
//
// CTest makes it once per run (RealRun.Make, the fixture `fsae_real_run`, tests/real_run's
// CMakeLists) and hands its folder to every test that requires the fixture in FSAE_REAL_RUN:
// each test process used to make its own, 6 s each in Release and 30 s under ASan. A test
// binary run by hand, without FSAE_REAL_RUN, makes its own under its work folder.

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/car_state_checks.hpp"  // kSlow

namespace fsae::test {

struct RealRun {
  std::filesystem::path run_dir;  // <folder>/runs/<name>/, read only: copy it to change it
  std::string error;              // why there is none (with the processes' logs)
};

// Makes `folder` (removed first) and a run directory under it. Blocks for ~10 s.
RealRun make_real_run(const std::filesystem::path& folder);

// The fixture's run (FSAE_REAL_RUN names its folder), or make_real_run(own_folder) without one.
RealRun shared_real_run(const std::filesystem::path& own_folder);

// Runs a command line (each argument quoted) with its output in `out_file`; exit code or -1.
int run_command(const std::vector<std::string>& args, const std::filesystem::path& out_file);
std::string read_all(const std::filesystem::path& p);

}  // namespace fsae::test
