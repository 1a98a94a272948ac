// fsae-control's unit command line run as systemd would, against fsae-sim: READY=1 once its
// devices are up (and then every device streams), WATCHDOG=1 while its
// loop runs on time, none while the loop is stopped (SIGSTOP: no cycles, then a deadline miss),
// and pings again once it has run clean for a second of cycles (the exact boundaries of that
// rule are LoopLiveness's unit tests).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "ipc/shm_segment.hpp"
#include "msg/control_segment.hpp"
#include "tests/deploy/service_run.hpp"
#include "tests/support/control_test_sets.hpp"

namespace fsae::deploy::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(ControlUnit, ReadyWithDevicesUpPingsOnlyWhileTheLoopRuns) {
  const std::string unit = std::string(FSAE_DEPLOY_DIR) + "/systemd/fsae-control.service";
  ASSERT_EQ(service_keys(unit).at("Type"), "notify");
  ASSERT_EQ(exec_start_argv(unit).at(0), "/usr/bin/fsae-control");
  const std::string tag = std::to_string(::getpid());
  const fs::path dir = fs::temp_directory_path() / ("fsae-deploy-control-" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "log.txt").string();
  const std::string shm = "/fsae_deploy_control_" + tag;
  // Whatever an assertion cuts short, no process, segment or directory outlives the test.
  struct Processes {
    safety::test::Child sim, control;
    std::string shm;
    fs::path dir;
    ~Processes() {
      control.kill_and_reap();
      sim.signal(SIGTERM);
      (void)sim.wait_exit();
      ipc::ShmSegment::remove(shm);
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } p{{}, {}, shm, dir};
  p.sim = safety::test::spawn(
      {FSAE_SIM_BIN, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
       (dir / "sim").string(), "--lidar-port", "0", "--duration", "600", "--rt-priority", "0",
       "--set", "drivers.gpio.shm_name=/fsae_gpio_deploy_" + tag},
      log);
  ASSERT_TRUE(
      safety::test::wait_until([&] { return fs::exists(dir / "sim" / "devices.json"); }, 20s));
  // The conffile's values, then this test's stand-ins for the car: the simulator's devices, a
  // private segment, no watchdog, and the shared test settings (no RT priorities: the VM is
  // shared; tests/support/control_test_sets.hpp).
  std::vector<std::string> argv = mapped_exec_start(unit, FSAE_CONTROL_BIN);
  const std::vector<std::string> stand_ins = {
      "--devices", (dir / "sim" / "devices.json").string(), "--set",
      "car.app.control_shm_name=" + shm, "--set", "car.app.run_dir_root=" + (dir / "runs").string(),
      "--set", "safety_link.shm_name=",
      // 50 Hz: a 20 ms period, which SCHED_OTHER on a shared VM rarely misses (every miss
      // withholds the pings for a second of cycles, as on the car).
      "--set", "loop.rate_hz=50"};
  argv.insert(argv.end(), stand_ins.begin(), stand_ins.end());
  const std::vector<std::string> shared = fsae::test::control_test_sets();
  argv.insert(argv.end(), shared.begin(), shared.end());
  NotifyReceiver rx((dir / "notify").string());
  // 400 ms: a ping earned every 200 ms, a sample every 100 ms (the unit's 3 s works the same,
  // only slower).
  p.control = spawn_as_service(argv, {"NOTIFY_SOCKET=" + rx.path(), "WATCHDOG_USEC=400000"}, log);
  ASSERT_TRUE(saw_from(rx, p.control.pid, "READY", 1, 60000)) << log;
  auto segment = ipc::ShmObject<msg::ControlShm>::attach(shm, 5s);
  msg::VehicleState s{};
  // READY follows start-up (every device opened and answering); the loop then judges each
  // stream fresh within its first cycles (the low-level board's first ACK comes a little later).
  EXPECT_TRUE(safety::test::wait_until(
      [&] {
        if (!segment->state.try_load(s)) return false;
        for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
          if (s.device_health[d] != static_cast<std::uint8_t>(msg::DeviceHealth::streaming)) {
            return false;
          }
        }
        return true;
      },
      20s))
      << "not every device streaming after READY";
  EXPECT_TRUE(saw_from(rx, p.control.pid, "WATCHDOG", 3, 30000));

  p.control.signal(SIGSTOP);
  std::this_thread::sleep_for(300ms);
  while (rx.receive_blocking(0)) {
  }
  EXPECT_FALSE(rx.receive_blocking(1000)) << "a stopped loop was pinged";
  p.control.signal(SIGCONT);
  // The stalled cycle ended long after its next release: a deadline miss (published with the
  // cycle after it).
  EXPECT_TRUE(safety::test::wait_until(
      [&] { return segment->state.try_load(s) && s.deadline_misses > 0; }, 10s))
      << "the stall was not counted as a deadline miss";
  EXPECT_TRUE(saw_from(rx, p.control.pid, "WATCHDOG", 2, 30000)) << "no pings after the stall";
  p.control.signal(SIGTERM);
  EXPECT_TRUE(saw_from(rx, p.control.pid, "STOPPING", 1, 10000));
  EXPECT_EQ(p.control.wait_exit(), 0) << "fsae-control did not stop cleanly on SIGTERM";
}

}  // namespace
}  // namespace fsae::deploy::test
