// fsae-sim as the safety hardware of the real fsae-watchdog (issue 13 item 5): the external
// watchdog cuts drive power and brakes when the supervisor stops toggling, and the supervisor,
// reading the hardware back on fsae-sim's sense lines, trips with hardware_mismatch instead of
// showing Ready (the base station had kept showing "driving"). Human-on-board mode, so no base
// station is needed: Ready already closes the relay and releases the brake.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "drivers/gpio/gpio_sim.hpp"
#include "safety/link/key_file.hpp"
#include "safety/supervisor.hpp"
#include "sim/app/ctl_socket.hpp"
#include "tests/safety/fast_arming.hpp"
#include "tests/safety/processes.hpp"
#include "tests/safety/sim_lines.hpp"

namespace fsae::sim {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using safety::test::Child;
using safety::test::spawn;
using safety::test::wait_until;

struct SimAndWatchdog {
  fs::path dir = fs::temp_directory_path() / ("fsae-sim-safety-" + std::to_string(::getpid()));
  std::string log = (dir / "log.txt").string();
  std::string gpio = safety::test::unique_name("simgpio");
  std::string shm_name = safety::test::unique_name("simsafety");
  Child sim, watchdog, control;
  std::optional<ipc::ShmObject<msg::SafetyShm>> shm;

  SimAndWatchdog() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string key = (dir / "heartbeat.key").string();
    safety::generate_key_file(key);
    sim = spawn({FSAE_SIM_BINARY, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
                 dir.string(), "--lidar-port", "0", "--duration", "60", "--rt-priority", "0",
                 "--set", "drivers.gpio.shm_name=" + gpio},
                log);
    (void)wait_until([&] { return fs::exists(dir / "devices.json"); }, 10s);
    std::vector<std::string> args = {
        FSAE_WATCHDOG_BINARY,
        "--set",
        "watchdog.key_file=" + key,
        "--set",
        "watchdog.port=" + std::to_string(safety::test::free_udp_port()),
        "--set",
        "watchdog.bind_address=127.0.0.1",
        "--set",
        "watchdog.shm_name=" + shm_name,
        "--set",
        "watchdog.fifo_priority=0",
        "--set",
        "watchdog.lock_memory=false",
        "--set",
        "watchdog.default_mode=human_on_board",
        "--set",
        "drivers.gpio.shm_name=" + gpio};
    for (const std::string& a : safety::test::fast_arming_args()) args.push_back(a);
    watchdog = spawn(args, log);
    shm.emplace(ipc::ShmObject<msg::SafetyShm>::attach(shm_name, std::chrono::seconds(5)));
    control = spawn({FSAE_STANDIN_BINARY, shm_name}, log);
  }
  ~SimAndWatchdog() {
    control.kill_and_reap();
    watchdog.kill_and_reap();
    sim.kill_and_reap();
    shm.reset();
    ipc::ShmSegment::remove(shm_name);
    drivers::gpio::SimHardware::remove(gpio);
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string ctl(const std::vector<std::string>& words) const {
    return app::ctl_request_blocking((dir / "ctl.sock").string(), words);
  }
  nlohmann::json sim_status() const { return nlohmann::json::parse(ctl({"status"})); }
  msg::WatchdogStatus status() const {
    msg::WatchdogStatus s{};
    (void)(*shm)->watchdog.try_load(s);
    return s;
  }
  safety::State state() const { return static_cast<safety::State>(status().state); }
  std::string log_text() const {
    std::ifstream f(log);
    return {std::istreambuf_iterator<char>(f), {}};
  }
};

TEST(SimSafetyProcess, ExternalWatchdogCutsPowerAndTheSupervisorTripsOnTheReadBack) {
  SimAndWatchdog r;
  ASSERT_TRUE(fs::exists(r.dir / "devices.json")) << r.log_text();
  ASSERT_TRUE(wait_until([&] { return r.status().cycles > 20; }, 5s)) << r.log_text();
  EXPECT_EQ(r.status().readback_wired, 1);
  EXPECT_EQ(r.status().brake_sense, 1);  // fsae-sim: braked before anything released it
  ASSERT_EQ(r.ctl({"arm", "down"}), "ok");
  ASSERT_TRUE(wait_until([&] {
    return static_cast<safety::ArmStep>(r.status().arm_step) == safety::ArmStep::wait_release;
  })) << r.log_text();
  ASSERT_EQ(r.ctl({"arm", "up"}), "ok");
  ASSERT_TRUE(wait_until([&] { return r.state() == safety::State::ready; })) << r.log_text();
  // Human on board, Ready: relay closed, brake released, and the hardware says so.
  ASSERT_TRUE(wait_until([&] {
    const auto s = r.sim_status();
    return s["drive_power"] == true && s["brake_applied"] == false;
  })) << r.sim_status().dump();
  ASSERT_TRUE(wait_until([&] {
    const msg::WatchdogStatus st = r.status();
    return st.drive_power_sense == 1 && st.brake_sense == 0;
  }));

  r.watchdog.signal(SIGSTOP);  // the alive line stops toggling; the release line stays active
  ASSERT_TRUE(wait_until([&] { return r.sim_status()["watchdog_tripped"] == true; }, 2s));
  const auto s = r.sim_status();
  EXPECT_EQ(s["drive_power"], false);
  EXPECT_EQ(s["brake_applied"], true);         // fail-safe: no live supervisor, no release
  EXPECT_EQ(r.state(), safety::State::ready);  // what it published before it stopped
  r.watchdog.signal(SIGCONT);
  ASSERT_TRUE(wait_until([&] { return r.state() == safety::State::emergency; }, 3s))
      << r.log_text();
  const msg::WatchdogStatus st = r.status();
  EXPECT_EQ(static_cast<safety::TripReason>(st.trip_reason), safety::TripReason::hardware_mismatch)
      << safety::to_string(static_cast<safety::TripReason>(st.trip_reason));
  EXPECT_EQ(st.drive_power_sense, 0);
  EXPECT_EQ(st.relay_closed, 0);
  EXPECT_EQ(st.brake_applied, 1);
}

}  // namespace
}  // namespace fsae::sim
