#include "tests/mcap/run_rig.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "tests/safety/processes.hpp"
#include "tests/support/control_test_sets.hpp"

namespace fsae::mcap::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using safety::test::Child;
using safety::test::spawn;
using safety::test::wait_until;

}  // namespace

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

RealRun make_real_run(const fs::path& work) {
  RealRun r;
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string tag = std::to_string(::getpid());
  const std::string shm = "/fsae_control_mcaptest_" + tag;
  Child sim =
      spawn({FSAE_SIM_BINARY, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
             (work / "sim").string(), "--lidar-port", "0", "--duration", "120", "--rt-priority",
             "0", "--set", "drivers.gpio.shm_name=/fsae_gpio_mcaptest_" + tag},
            (work / "sim.log").string());
  Child control;
  const auto ctl = [&](const std::vector<std::string>& words) {
    std::vector<std::string> args = {FSAE_CONTROL_BINARY,      "ctl", "--shm", shm, "--timeout-s",
                                     std::to_string(5 * kSlow)};
    args.insert(args.end(), words.begin(), words.end());
    return run_command(args, work / "ctl.out");
  };
  const auto finish = [&](const std::string& error) {
    r.error = error;
    control.signal(SIGTERM);
    if (control.pid > 0) (void)control.wait_exit();
    (void)run_command({FSAE_SIM_BINARY, "ctl", "--run-dir", (work / "sim").string(), "quit"},
                      work / "quit.out");
    if (sim.pid > 0 &&
        !wait_until([&] { return ::waitpid(sim.pid, nullptr, WNOHANG) == sim.pid; }, kSlow * 5s)) {
      sim.kill_and_reap();
    }
    return r;
  };
  if (!wait_until([&] { return fs::exists(work / "sim" / "devices.json"); }, kSlow * 20s)) {
    return finish("fsae-sim did not start: " + read_all(work / "sim.log"));
  }
  std::vector<std::string> args = {FSAE_CONTROL_BINARY, "--devices",
                                   (work / "sim" / "devices.json").string()};
  for (const std::string& kv :
       {"car.app.control_shm_name=" + shm, "car.app.run_dir_root=" + (work / "runs").string()}) {
    args.insert(args.end(), {"--set", kv});
  }
  const std::vector<std::string> sets = fsae::test::control_test_sets();
  args.insert(args.end(), sets.begin(), sets.end());
  control = spawn(args, (work / "control.log").string());
  const auto streaming = [&] {
    if (ctl({"status"}) != 0) return false;
    const nlohmann::json s = nlohmann::json::parse(read_all(work / "ctl.out"), nullptr, false);
    if (!s.is_object() || !s.contains("device_health")) return false;
    for (const char* d : {"gps", "imu", "lidar", "lowlevel"}) {
      if (s["device_health"][d] != "streaming") return false;
    }
    return true;
  };
  if (!wait_until(streaming, kSlow * 40s)) {
    return finish("devices never all streamed: " + read_all(work / "control.log"));
  }
  if (ctl({"load-map", "config/maps/example-loop.wyp"}) != 0) {
    return finish("load-map refused: " + read_all(work / "ctl.out"));
  }
  if (ctl({"mode", "record"}) != 0) return finish("record refused: " + read_all(work / "ctl.out"));
  std::this_thread::sleep_for(kSlow * 3s);
  if (ctl({"mode", "idle"}) != 0) return finish("idle refused: " + read_all(work / "ctl.out"));
  std::this_thread::sleep_for(kSlow * 1s);
  control.signal(SIGTERM);
  if (control.wait_exit() != 0)
    return finish("fsae-control failed: " + read_all(work / "control.log"));
  for (const auto& e : fs::directory_iterator(work / "runs")) r.run_dir = e.path();
  return finish(r.run_dir.empty() ? "no run directory made" : "");
}

}  // namespace fsae::mcap::test
