// Record, then replay, as processes: fsae-sim + fsae-control for ~10 s with every device
// streaming (a map loaded, record mode while the simulated car is moved, idle again, so the
// run holds operator commands, a map offer and a saved recording), then fsae-replay on its run
// directory must find every cycle identical; a copy with one byte of one cycle's recorded
// command flipped must make it exit 1 naming that cycle. Waits are generous: the VM is shared.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "msg/cycle_record.hpp"
#include "tests/safety/processes.hpp"
#include "tests/support/control_test_sets.hpp"

namespace fsae::car {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using safety::test::Child;
using safety::test::spawn;
using safety::test::wait_until;

// Sanitized builds run every process several times slower: the waits scale, the checks do not.
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
constexpr int kSlow = 5;
#else
constexpr int kSlow = 1;
#endif

struct Finished {
  int code = -1;
  std::string out;
};

Finished run(const std::vector<std::string>& args, const fs::path& out_file) {
  std::string line;
  for (const auto& a : args) line += "'" + a + "' ";
  const int status = std::system((line + ">" + out_file.string() + " 2>&1").c_str());
  std::stringstream o;
  o << std::ifstream(out_file).rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, o.str()};
}

std::string read_all(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

class ReplayProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    tag_ = std::to_string(::getpid());
    dir_ = fs::temp_directory_path() / ("fsae-replay-test-" + tag_);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    shm_ = "/fsae_control_replaytest_" + tag_;
    sim_ =
        spawn({FSAE_SIM_BINARY, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
               (dir_ / "sim").string(), "--lidar-port", "0", "--duration", "120", "--rt-priority",
               "0", "--set", "drivers.gpio.shm_name=/fsae_gpio_replaytest_" + tag_},
              (dir_ / "sim.log").string());
    ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / "sim" / "devices.json"); }, kSlow * 20s))
        << read_all(dir_ / "sim.log");
  }
  void TearDown() override {
    control_.signal(SIGTERM);
    if (control_.pid > 0) (void)control_.wait_exit();
    (void)run({FSAE_SIM_BINARY, "ctl", "--run-dir", (dir_ / "sim").string(), "quit"}, dir_ / "q");
    if (sim_.pid > 0) {
      if (!wait_until([&] { return ::waitpid(sim_.pid, nullptr, WNOHANG) == sim_.pid; },
                      kSlow * 5s)) {
        sim_.kill_and_reap();
      }
      sim_.pid = -1;
    }
    fs::remove_all(dir_);
  }

  Finished ctl(const std::vector<std::string>& words) {
    std::vector<std::string> args = {FSAE_CONTROL_BINARY,      "ctl", "--shm", shm_, "--timeout-s",
                                     std::to_string(5 * kSlow)};
    args.insert(args.end(), words.begin(), words.end());
    return run(args, dir_ / "ctl.out");
  }
  nlohmann::json status() {
    const Finished r = ctl({"status"});
    return r.code == 0 ? nlohmann::json::parse(r.out, nullptr, false) : nlohmann::json();
  }

  std::string tag_, shm_;
  fs::path dir_;
  Child sim_, control_;
};

TEST_F(ReplayProcess, EveryCycleOfARealRunReplaysBitForBitAndAFlippedByteIsNamed) {
  std::vector<std::string> args = {
      FSAE_CONTROL_BINARY,
      "--devices",
      (dir_ / "sim" / "devices.json").string(),
      "--set",
      "car.app.control_shm_name=" + shm_,
      "--set",
      "car.app.run_dir_root=" + (dir_ / "runs").string(),
  };
  const std::vector<std::string> sets = fsae::test::control_test_sets();
  args.insert(args.end(), sets.begin(), sets.end());
  control_ = spawn(args, (dir_ / "control.log").string());
  const auto streaming = [&] {
    const nlohmann::json s = status();
    if (!s.is_object()) return false;
    for (const char* d : {"gps", "imu", "lidar", "lowlevel"}) {
      if (s["device_health"][d] != "streaming") return false;
    }
    return true;
  };
  ASSERT_TRUE(wait_until(streaming, kSlow * 40s)) << read_all(dir_ / "control.log");
  ASSERT_EQ(ctl({"load-map", "config/maps/example-loop.wyp"}).code, 0);
  ASSERT_EQ(ctl({"mode", "record"}).code, 0) << read_all(dir_ / "ctl.out");
  const nlohmann::json before = status();
  ASSERT_EQ(run({FSAE_SIM_BINARY, "ctl", "--run-dir", (dir_ / "sim").string(), "teleport",
                 std::to_string(before["east_m"].get<double>() + 30.0),
                 std::to_string(before["north_m"].get<double>()), "90"},
                dir_ / "teleport.out")
                .code,
            0);
  std::this_thread::sleep_for(kSlow * 4s);
  ASSERT_EQ(ctl({"mode", "idle"}).code, 0) << read_all(dir_ / "ctl.out");
  std::this_thread::sleep_for(kSlow * 3s);
  control_.signal(SIGTERM);
  ASSERT_EQ(control_.wait_exit(), 0) << read_all(dir_ / "control.log");
  control_.pid = -1;

  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(dir_ / "runs")) runs.push_back(e.path());
  ASSERT_EQ(runs.size(), 1U);
  const fs::path run_dir = runs[0];
  for (const char* f :
       {"config.toml", "cycles.bin", "events.bin", "summary.json", "captures/gps.cap",
        "captures/imu.cap", "captures/lidar.cap", "captures/lowlevel.cap", "maps/offer-1.map"}) {
    EXPECT_TRUE(fs::exists(run_dir / f)) << f;
  }
  const nlohmann::json summary = nlohmann::json::parse(read_all(run_dir / "summary.json"));
  EXPECT_GT(summary["run"]["mb_per_min"].get<double>(), 0.0);
  EXPECT_EQ(summary["run"]["recording_stopped_at_cap"], false);
  const std::uint64_t cycles = summary["run"]["cycles_written"];
  EXPECT_GT(cycles, 500U);
  EXPECT_GE(summary["run"]["events_written"].get<std::uint64_t>(), 4U) << "commands and the offer";

  const Finished replay =
      run({FSAE_REPLAY_BINARY, run_dir.string(), "--json"}, dir_ / "replay.out");
  ASSERT_EQ(replay.code, 0) << replay.out;
  const nlohmann::json r = nlohmann::json::parse(replay.out);
  EXPECT_EQ(r["identical"], true);
  EXPECT_EQ(r["cycles"], cycles);
  EXPECT_EQ(r["matched"], cycles) << "100 % of cycles identical";
  std::printf(
      "replay: %llu cycles, %.3f s wall for %.2f s of run, %.1fx real time; run %.2f MB/min\n",
      static_cast<unsigned long long>(cycles), r["wall_s"].get<double>(), r["run_s"].get<double>(),
      r["speedup"].get<double>(), summary["run"]["mb_per_min"].get<double>());

  // One byte of one cycle's recorded command (its brake) flipped in a copy: named, exit 1.
  const fs::path flipped = dir_ / "flipped";
  fs::copy(run_dir, flipped, fs::copy_options::recursive);
  const std::size_t k = cycles / 2;
  msg::CycleRecord rec{};
  {
    std::fstream f(flipped / "cycles.bin", std::ios::in | std::ios::out | std::ios::binary);
    const auto at = static_cast<std::streamoff>(sizeof(msg::RunFileHeader) + k * sizeof rec);
    f.seekg(at);
    f.read(reinterpret_cast<char*>(&rec), sizeof rec);
    rec.command.brake_cmd = static_cast<std::uint8_t>(rec.command.brake_cmd ^ 0x01);
    f.seekp(at);
    f.write(reinterpret_cast<const char*>(&rec), sizeof rec);
  }
  const Finished bad = run({FSAE_REPLAY_BINARY, flipped.string()}, dir_ / "bad.out");
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find("cycle " + std::to_string(rec.cycle) + " differs in command.brake_cmd"),
            std::string::npos)
      << bad.out;

  // A run directory cut short (its cycle log gone) is named, not a crash.
  fs::remove(flipped / "cycles.bin");
  const Finished cut = run({FSAE_REPLAY_BINARY, flipped.string()}, dir_ / "cut.out");
  EXPECT_EQ(cut.code, 2);
  EXPECT_NE(cut.out.find("cycles.bin: missing"), std::string::npos) << cut.out;
}

}  // namespace
}  // namespace fsae::car
