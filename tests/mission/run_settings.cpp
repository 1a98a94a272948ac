#include "tests/mission/run_settings.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "safety/link/key_file.hpp"
#include "tests/safety/fast_arming.hpp"
#include "tests/safety/processes.hpp"

namespace fsae::mission {

RunSettings make_run_settings(const std::filesystem::path& run_root, const std::string& scenario) {
  const auto now_s = std::chrono::duration_cast<std::chrono::seconds>(
                         std::chrono::system_clock::now().time_since_epoch())
                         .count();
  const std::string tag = std::to_string(now_s) + "_" + std::to_string(::getpid());
  RunSettings s;
  s.run_dir = std::filesystem::absolute(run_root / ("mission-" + tag));
  s.sim_dir = s.run_dir / "sim";
  std::filesystem::create_directories(s.sim_dir);
  s.key_file = (s.run_dir / "heartbeat.key").string();
  safety::generate_key_file(s.key_file);
  s.watchdog_port = safety::test::free_udp_port();
  s.safety_shm = "/fsae_mission_safety_" + tag;
  s.control_shm = "/fsae_mission_control_" + tag;
  s.gpio_shm = "/fsae_mission_gpio_" + tag;
  s.scenario = std::filesystem::absolute(scenario).string();
  return s;
}

std::vector<std::string> sim_command(const Binaries& b, const RunSettings& s) {
  std::vector<std::string> cmd = {b.sim,       "--scenario", s.scenario,
                                  "--run-dir", s.sim_dir,    "--lidar-port",
                                  "0",         "--set",      "drivers.gpio.shm_name=" + s.gpio_shm};
  for (const std::string& set : s.sim_sets) cmd.insert(cmd.end(), {"--set", set});
  return cmd;
}

std::vector<std::string> watchdog_command(const Binaries& b, const RunSettings& s) {
  std::vector<std::string> cmd = {b.watchdog,
                                  "--set",
                                  "watchdog.key_file=" + s.key_file,
                                  "--set",
                                  "watchdog.port=" + std::to_string(s.watchdog_port),
                                  "--set",
                                  "watchdog.bind_address=127.0.0.1",
                                  "--set",
                                  "watchdog.car_id=" + std::to_string(s.car_id),
                                  "--set",
                                  "watchdog.shm_name=" + s.safety_shm,
                                  "--set",
                                  "drivers.gpio.shm_name=" + s.gpio_shm};
  if (!s.watchdog_config.empty()) cmd.insert(cmd.end(), {"--config", s.watchdog_config});
  const std::vector<std::string> fast = safety::test::fast_arming_args();
  cmd.insert(cmd.end(), fast.begin(), fast.end());
  for (const std::string& set : s.watchdog_sets) cmd.insert(cmd.end(), {"--set", set});
  return cmd;
}

std::vector<std::string> basestation_command(const Binaries& b, const RunSettings& s) {
  // The base station runs on its own PC; on this shared machine SCHED_FIFO 10 (when we may)
  // stands for that, as in the fault-injection bench, so a build next door does not starve its
  // heartbeats into a base_link_lost trip. Headless: keys come from a pipe, and its status line
  // (printed at each change when stdout is not a terminal) goes to its log.
  std::vector<std::string> cmd;
  if (::geteuid() == 0 && ::access("/usr/bin/chrt", X_OK) == 0) cmd = {"/usr/bin/chrt", "-f", "10"};
  for (const std::string& a :
       {b.basestation, std::string("--set"), "basestation.key_file=" + s.key_file,
        std::string("--set"), std::string("basestation.car_address=127.0.0.1"),
        std::string("--set"), "basestation.car_port=" + std::to_string(s.watchdog_port),
        std::string("--set"), "basestation.car_id=" + std::to_string(s.car_id),
        std::string("--set"), std::string("basestation.bind_address=127.0.0.1")}) {
    cmd.push_back(a);
  }
  if (!s.basestation_config.empty()) cmd.insert(cmd.end(), {"--config", s.basestation_config});
  return cmd;
}

std::vector<std::string> control_command(const Binaries& b, const RunSettings& s,
                                         const std::string& devices_json) {
  std::vector<std::string> cmd = {b.control,
                                  "--devices",
                                  devices_json,
                                  "--safety-shm",
                                  s.safety_shm,
                                  "--set",
                                  "car.app.control_shm_name=" + s.control_shm,
                                  "--set",
                                  "car.app.run_dir_root=" + control_run_root(s).string(),
                                  "--report-json",
                                  (s.run_dir / "control-report.json").string(),
                                  "--histogram-file",
                                  (s.run_dir / "control-wake-histogram.txt").string()};
  if (!s.control_config.empty()) cmd.insert(cmd.end(), {"--config", s.control_config});
  return cmd;
}

std::filesystem::path control_run_root(const RunSettings& s) {
  return s.run_dir / "control-runs";
}

std::vector<std::string> control_loop_only_command(const Binaries& b, const RunSettings& s) {
  return {b.control,          "--loop-only",
          "--duration-s",     "86400",
          "--safety-shm",     s.safety_shm,
          "--report-json",    (s.run_dir / "control-report.json").string(),
          "--histogram-file", (s.run_dir / "control-wake-histogram.txt").string()};
}

std::vector<std::string> control_ctl_command(const Binaries& b, const RunSettings& s,
                                             const std::vector<std::string>& words) {
  std::vector<std::string> cmd = {b.control, "ctl", "--shm", s.control_shm};
  cmd.insert(cmd.end(), words.begin(), words.end());
  return cmd;
}

}  // namespace fsae::mission
