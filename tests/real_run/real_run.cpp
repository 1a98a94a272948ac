#include "tests/real_run/real_run.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/safety/processes.hpp"
#include "tests/support/control_test_sets.hpp"

namespace fsae::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using safety::test::Child;
using safety::test::spawn;
using safety::test::wait_until;

std::string read_all(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

int run_command(const std::vector<std::string>& args, const fs::path& out_file) {
  std::string line;
  for (const auto& a : args) line += "'" + a + "' ";
  const int status = std::system((line + ">'" + out_file.string() + "' 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

RealRun make_real_run(const fs::path& folder) {
  RealRun r;
  fs::remove_all(folder);
  fs::create_directories(folder);
  const std::string tag = std::to_string(::getpid());
  const std::string shm = "/fsae_control_realrun_" + tag;
  const fs::path sim_dir = folder / "sim";
  Child sim = spawn({FSAE_SIM_BINARY, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
                     sim_dir.string(), "--lidar-port", "0", "--duration", "120", "--rt-priority",
                     "0", "--set", "drivers.gpio.shm_name=/fsae_gpio_realrun_" + tag},
                    (folder / "sim.log").string());
  Child control;
  const auto ctl = [&](const std::vector<std::string>& words) {
    std::vector<std::string> args = {FSAE_CONTROL_BINARY,      "ctl", "--shm", shm, "--timeout-s",
                                     std::to_string(5 * kSlow)};
    args.insert(args.end(), words.begin(), words.end());
    return run_command(args, folder / "ctl.out");
  };
  const auto status = [&] {
    if (ctl({"status"}) != 0) return nlohmann::json();
    return nlohmann::json::parse(read_all(folder / "ctl.out"), nullptr, false);
  };
  const auto finish = [&](const std::string& error) {
    r.error = error;
    control.signal(SIGTERM);
    if (control.pid > 0) (void)control.wait_exit();
    (void)run_command({FSAE_SIM_BINARY, "ctl", "--run-dir", sim_dir.string(), "quit"},
                      folder / "quit.out");
    if (sim.pid > 0 &&
        !wait_until([&] { return ::waitpid(sim.pid, nullptr, WNOHANG) == sim.pid; }, kSlow * 5s)) {
      sim.kill_and_reap();
    }
    return r;
  };
  if (!wait_until([&] { return fs::exists(sim_dir / "devices.json"); }, kSlow * 20s)) {
    return finish("fsae-sim did not start: " + read_all(folder / "sim.log"));
  }
  std::vector<std::string> args = {FSAE_CONTROL_BINARY, "--devices",
                                   (sim_dir / "devices.json").string()};
  for (const std::string& kv :
       {"car.app.control_shm_name=" + shm, "car.app.run_dir_root=" + (folder / "runs").string()}) {
    args.insert(args.end(), {"--set", kv});
  }
  const std::vector<std::string> sets = control_test_sets();
  args.insert(args.end(), sets.begin(), sets.end());
  control = spawn(args, (folder / "control.log").string());
  if (!wait_until([&] { return every_device_streaming(status()); }, kSlow * 40s)) {
    return finish("devices never all streamed: " + read_all(folder / "control.log"));
  }
  if (ctl({"load-map", "config/maps/example-loop.wyp"}) != 0) {
    return finish("load-map refused: " + read_all(folder / "ctl.out"));
  }
  // Recording starts from the estimate, which a loaded machine can leave uninitialised a while
  // after every device streams.
  if (!wait_until([&] { return estimate_ready(status()); }, kSlow * 20s)) {
    return finish("the estimate never became ready: " + read_all(folder / "ctl.out"));
  }
  if (ctl({"mode", "record"}) != 0)
    return finish("record refused: " + read_all(folder / "ctl.out"));
  // The simulated car moved 30 m while recording: the recording has waypoints to save.
  const nlohmann::json before = status();
  if (!before.is_object())
    return finish("no status in record mode: " + read_all(folder / "ctl.out"));
  if (run_command({FSAE_SIM_BINARY, "ctl", "--run-dir", sim_dir.string(), "teleport",
                   std::to_string(before["east_m"].get<double>() + 30.0),
                   std::to_string(before["north_m"].get<double>()), "90"},
                  folder / "teleport.out") != 0) {
    return finish("teleport refused: " + read_all(folder / "teleport.out"));
  }
  std::this_thread::sleep_for(kSlow * 4s);
  if (ctl({"mode", "idle"}) != 0) return finish("idle refused: " + read_all(folder / "ctl.out"));
  std::this_thread::sleep_for(kSlow * 3s);
  control.signal(SIGTERM);
  const int code = control.wait_exit();
  control.pid = -1;
  if (code != 0) return finish("fsae-control failed: " + read_all(folder / "control.log"));
  std::size_t runs = 0;
  for (const auto& e : fs::directory_iterator(folder / "runs")) r.run_dir = e.path(), ++runs;
  if (runs != 1) return finish(std::to_string(runs) + " run directories made, not 1");
  return finish("");
}

RealRun shared_real_run(const fs::path& own_folder) {
  const char* fixture = std::getenv("FSAE_REAL_RUN");
  if (fixture == nullptr || *fixture == '\0') return make_real_run(own_folder);
  RealRun r;
  const fs::path runs = fs::path(fixture) / "runs";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(runs, ec)) r.run_dir = e.path();
  if (r.run_dir.empty() || !fs::exists(r.run_dir / "summary.json")) {
    r.error = "FSAE_REAL_RUN=" + std::string(fixture) +
              " holds no finished run directory (RealRun.Make, the fixture's setup, made none: "
              "see its output)";
  }
  return r;
}

}  // namespace fsae::test
