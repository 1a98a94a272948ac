#pragma once
// fsae-replay's engine: a run directory's captured bytes through the same parsers, routers
// (car/run/stream_routers.hpp), adapters and ControlCycle as fsae-control, cycle by cycle in
// the recorded order and times, as fast as the machine goes; every cycle's outputs compared
// bit for bit with what the car computed.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "car/app/control_job.hpp"

namespace fsae::car {

struct ReplayResult {
  bool identical = false;  // every cycle matched
  std::uint64_t cycles = 0, matched = 0;
  // The first cycle that differs (or could not be fed): which field, both values.
  std::uint64_t first_cycle = 0;
  std::string field, recorded, replayed;
  double wall_s = 0, run_s = 0, speedup = 0;
  std::uint64_t partial_bytes = 0;    // a trailing part record left out (power lost)
  std::uint64_t capture_dropped = 0;  // records the run could not capture (summary.json)
  bool summary_present = false;       // false: the run ended without its summary
};

// Throws std::runtime_error naming what is missing or foreign (a directory that is not a run,
// a log of another layout, a capture of another device or version).
ReplayResult replay_run(const std::filesystem::path& run_dir);

// The run's config.toml as fsae-control wrote it, read with every section the job binds (the
// console's lidar viewer places scans with it too). Throws naming the file.
JobSettings load_run_settings(const std::filesystem::path& run_dir);

nlohmann::ordered_json to_json(const ReplayResult& r);
// One line for people: "replay: 1234/1234 cycles identical in 0.41 s (30.2x real time)", or the
// first difference.
std::string describe(const ReplayResult& r);

}  // namespace fsae::car
