#pragma once
// The one set of settings a mission's processes share, generated for the run: the run
// directory, the heartbeat key, the watchdog's UDP port, the shared-memory names (safety
// segment, control segment, GPIO bank) and the car id. Every name carries the mission's pid
// and start time, so two missions (or a mission and a test run) on one machine never share a
// segment, a port or a directory. Nothing is typed by hand.

#include <filesystem>
#include <string>
#include <vector>

namespace fsae::mission {

struct Binaries {
  std::string sim, watchdog, basestation, control, bench_drive;
};

struct RunSettings {
  std::filesystem::path run_dir;  // everything of this run: logs, key, truth, reports
  std::filesystem::path sim_dir;  // fsae-sim's --run-dir (devices.json, truth.csv, ctl.sock)
  std::string key_file;
  int watchdog_port = 0;
  int car_id = 7;
  std::string safety_shm, control_shm, gpio_shm;
  std::string scenario;
  // fsae-control's --config overlay (scripts/mission --race: config/race.toml); empty: defaults.
  std::string control_config;
  // fsae-watchdog's and fsae-basestation's --config overlays (--race: config/race-watchdog.toml
  // and config/race-basestation.toml, the base link's race timeout and rate); empty: defaults.
  std::string watchdog_config, basestation_config;
  // Extra --set words for fsae-watchdog and fsae-sim (the functional CTest's relaxed timeouts).
  std::vector<std::string> watchdog_sets, sim_sets;
};

// Creates run_root/mission-<time>-<pid>/ and the key file in it; picks a free UDP port.
[[nodiscard]] RunSettings make_run_settings(const std::filesystem::path& run_root,
                                            const std::string& scenario);

// The command lines, each from the one RunSettings.
[[nodiscard]] std::vector<std::string> sim_command(const Binaries& b, const RunSettings& s);
// The arming sequence is shortened as in the safety tests (tests/safety/fast_arming.hpp: about
// 0.2 s instead of 20 s, so a mission can re-arm between faults); the 5 s ready delay is not.
[[nodiscard]] std::vector<std::string> watchdog_command(const Binaries& b, const RunSettings& s);
[[nodiscard]] std::vector<std::string> basestation_command(const Binaries& b, const RunSettings& s);
// fsae-control, the whole job, on the simulated devices (devices_json: the one the mission
// wrote, whose low-level tty is the mission's cuttable link).
[[nodiscard]] std::vector<std::string> control_command(const Binaries& b, const RunSettings& s,
                                                       const std::string& devices_json);
// Where fsae-control makes its own run directories (car.app.run_dir_root): the recorded maps.
[[nodiscard]] std::filesystem::path control_run_root(const RunSettings& s);
// The loop machinery alone (--loop-only), for when the whole job is refused: it still writes
// the heartbeat the watchdog supervises, so the safety steps run against a real process.
[[nodiscard]] std::vector<std::string> control_loop_only_command(const Binaries& b,
                                                                 const RunSettings& s);
// `fsae-control ctl WORDS...` against this run's control segment.
[[nodiscard]] std::vector<std::string> control_ctl_command(const Binaries& b, const RunSettings& s,
                                                           const std::vector<std::string>& words);

}  // namespace fsae::mission
