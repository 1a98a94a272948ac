#pragma once
// A real run directory for the MCAP tests: fsae-sim + fsae-control for a few seconds with every
// device streaming, a map loaded (so an offer and its map file) and a spell in record mode (so
// operator commands in events.bin), then SIGTERM (so summary.json). The same steps as
// tests/replay's process test, with the waits scaled for sanitized builds.

#include <filesystem>
#include <string>
#include <vector>

namespace fsae::mcap::test {

// Sanitized builds run every process several times slower: the waits scale, the checks do not.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
inline constexpr int kSlow = 5;
#else
inline constexpr int kSlow = 1;
#endif

struct RealRun {
  std::filesystem::path run_dir;  // <work>/runs/<name>/
  std::string error;              // why none was made (with the processes' logs)
};

// Makes <work> (removed first) and a run directory under it. Blocks for ~10 s.
RealRun make_real_run(const std::filesystem::path& work);

// Runs a command line (each argument quoted) with its output in `out_file`; exit code or -1.
int run_command(const std::vector<std::string>& args, const std::filesystem::path& out_file);
std::string read_all(const std::filesystem::path& p);

}  // namespace fsae::mcap::test
