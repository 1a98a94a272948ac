#pragma once
// The mission's record/replay round trip: every run directory fsae-control made during the
// mission (one per start: the killed ones too) replayed with fsae-replay, which must
// reproduce every cycle bit for bit, faster than real time. Also reads each run's disk rate.

#include <filesystem>
#include <string>
#include <vector>

namespace fsae::mission {

struct ReplayFigures {
  std::string run_dir;
  bool identical = false;
  double cycles = 0, matched = 0, speedup = 0, run_s = 0;
  bool summary_present = false;  // false: fsae-control was killed (no summary at exit)
  double mb_per_min = 0;         // summary.json's; killed: the files' bytes over the run's time
  std::string error;             // fsae-replay's complaint when it could not compare
};

// Runs `replay_bin --json DIR` for each run directory under control_runs (oldest first).
[[nodiscard]] std::vector<ReplayFigures> replay_runs(const std::string& replay_bin,
                                                     const std::filesystem::path& control_runs,
                                                     const std::filesystem::path& log_dir);

}  // namespace fsae::mission
