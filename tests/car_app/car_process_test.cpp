// fsae-sim and fsae-control as real processes: the car starts from the simulator's
// devices.json, every device streams (VehicleState.device_health), `ctl status` answers, a
// missing device is refused by name, a malformed ctl word is refused, and the car's estimate
// follows the simulated car in record mode. Waits are bounded generously: the VM is shared.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "ipc/shm_segment.hpp"
#include "msg/safety_segment.hpp"
#include "safety/link/key_file.hpp"
#include "tests/safety/processes.hpp"
#include "tests/support/car_state_checks.hpp"
#include "tests/support/control_test_sets.hpp"

namespace fsae::car {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using fsae::test::kSlow;
using safety::test::Child;
using safety::test::spawn;
using safety::test::wait_until;

struct Finished {
  int code = -1;
  std::string out, err;
};

// Runs a command to its end, stdout and stderr kept apart.
Finished run(const std::vector<std::string>& args, const fs::path& dir) {
  static int n = 0;
  const fs::path out = dir / ("out" + std::to_string(++n)), err = dir / ("err" + std::to_string(n));
  std::string line;
  for (const auto& a : args) line += "'" + a + "' ";
  Finished r;
  const int status = std::system((line + ">" + out.string() + " 2>" + err.string()).c_str());
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::stringstream o, e;
  o << std::ifstream(out).rdbuf();
  e << std::ifstream(err).rdbuf();
  r.out = o.str();
  r.err = e.str();
  return r;
}

std::string read_all(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

class CarProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    tag_ = std::to_string(::getpid());
    dir_ = fs::temp_directory_path() / ("fsae-car-test-" + tag_);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    control_shm_ = "/fsae_control_test_" + tag_;
    sim_ =
        spawn({FSAE_SIM_BINARY, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
               (dir_ / "sim").string(), "--lidar-port", "0", "--duration", "600", "--rt-priority",
               "0", "--set", "drivers.gpio.shm_name=/fsae_gpio_cartest_" + tag_},
              (dir_ / "sim.log").string());
    ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / "sim" / "devices.json"); }, kSlow * 20s))
        << "fsae-sim did not come up: " << read_all(dir_ / "sim.log");
  }
  void TearDown() override {
    control_.signal(SIGTERM);
    if (control_.pid > 0) (void)control_.wait_exit();
    (void)run({FSAE_SIM_BINARY, "ctl", "--run-dir", (dir_ / "sim").string(), "quit"}, dir_);
    if (sim_.pid > 0) {
      if (!wait_until([&] { return ::waitpid(sim_.pid, nullptr, WNOHANG) == sim_.pid; },
                      kSlow * 5s)) {
        sim_.kill_and_reap();
      }
      sim_.pid = -1;
    }
    fs::remove_all(dir_);
  }

  // fsae-control's arguments for this test's simulator: no RT priorities (the tests run
  // beside others, unprivileged), its own control segment, no watchdog.
  std::vector<std::string> control_args(const fs::path& devices) const {
    std::vector<std::string> args = {FSAE_CONTROL_BINARY,
                                     "--devices",
                                     devices.string(),
                                     "--set",
                                     "car.app.control_shm_name=" + control_shm_,
                                     "--set",
                                     "car.app.run_dir_root=" + (dir_ / "runs").string()};
    const std::vector<std::string> sets = fsae::test::control_test_sets();
    args.insert(args.end(), sets.begin(), sets.end());
    return args;
  }

  Finished ctl(const std::vector<std::string>& words) const {
    std::vector<std::string> args = {FSAE_CONTROL_BINARY, "ctl",         "--shm",
                                     control_shm_,        "--timeout-s", std::to_string(5 * kSlow)};
    args.insert(args.end(), words.begin(), words.end());
    return run(args, dir_);
  }

  nlohmann::json status() const {
    const Finished r = ctl({"status"});
    if (r.code != 0) return nullptr;
    return nlohmann::json::parse(r.out, nullptr, false);
  }

  bool all_streaming() const { return fsae::test::every_device_streaming(status()); }

  void start_car() {
    control_ = spawn(control_args(dir_ / "sim" / "devices.json"), (dir_ / "control.log").string());
    ASSERT_TRUE(wait_until([&] { return all_streaming(); }, kSlow * 40s))
        << "not every device streaming; last status: " << ctl({"status"}).out << ctl({"status"}).err
        << "\ncontrol log:\n"
        << read_all(dir_ / "control.log");
  }

  std::string tag_, control_shm_;
  fs::path dir_;
  Child sim_, control_;
};

TEST_F(CarProcess, StartsFromDevicesJsonEveryDeviceStreamsAndCtlStatusAnswers) {
  start_car();
  const nlohmann::json s = status();
  EXPECT_EQ(s["car_mode"], "idle");
  EXPECT_GT(s["cycle"].get<std::uint64_t>(), 0U);
  EXPECT_LT(s["age_s"].get<double>(), 1.0) << "the state is published every cycle";
  // Clean exit: the report names every device with messages counted.
  control_.signal(SIGTERM);
  EXPECT_EQ(control_.wait_exit(), 0) << read_all(dir_ / "control.log");
  const std::string log = read_all(dir_ / "control.log");
  const auto at = log.find("{\n");
  ASSERT_NE(at, std::string::npos) << log;
  const nlohmann::json report = nlohmann::json::parse(log.substr(at), nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << log.substr(at);
  for (const char* d : {"gps", "imu", "lidar", "lowlevel"}) {
    EXPECT_GT(report["devices"][d]["messages"].get<std::uint64_t>(), 0U) << d;
  }
  EXPECT_GT(report["writer"]["frames_sent"].get<std::uint64_t>(), 0U);
  EXPECT_EQ(ctl({"status"}).code, 2) << "the segment goes with the car";
}

TEST_F(CarProcess, ASecondCarOnTheSameControlSegmentIsRefusedNamingTheFirst) {
  start_car();
  const Finished second = run(control_args(dir_ / "sim" / "devices.json"), dir_);
  EXPECT_EQ(second.code, 2) << second.err;
  EXPECT_NE(second.err.find("in use by a running fsae-control (pid " +
                            std::to_string(control_.pid) + ")"),
            std::string::npos)
      << second.err;
  // Untouched: still running and every device of it streaming (waited for: on a loaded machine
  // one sample can catch a device between two late messages).
  EXPECT_EQ(::kill(control_.pid, 0), 0) << "the first car is still running";
  EXPECT_TRUE(wait_until([&] { return all_streaming(); }, kSlow * 10s))
      << "the first car is untouched";
  // Killed, its segment stays behind: the state stops and ctl says there is no car.
  control_.kill_and_reap();
  std::this_thread::sleep_for(1200ms);
  const Finished gone = ctl({"status"});
  EXPECT_EQ(gone.code, 2) << gone.out;
  EXPECT_NE(gone.err.find("no car: its state is"), std::string::npos) << gone.err;
  // And its stale segment does not stop the next car.
  start_car();
}

TEST_F(CarProcess, AMissingDeviceIsRefusedByName) {
  std::ifstream in(dir_ / "sim" / "devices.json");
  nlohmann::json devices = nlohmann::json::parse(in);
  devices["imu_tty"] = "/dev/fsae-no-such-imu";
  std::ofstream(dir_ / "bad-devices.json") << devices.dump();
  std::vector<std::string> args = control_args(dir_ / "bad-devices.json");
  const Finished r = run(args, dir_);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("fsae-control: imu: ", 0), 0U) << r.err;
  EXPECT_NE(r.err.find("/dev/fsae-no-such-imu"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("No such file"), std::string::npos) << r.err;
}

TEST_F(CarProcess, AMalformedCtlWordIsRefusedAndNoCarIsSaid) {
  const Finished bad = ctl({"mode", "warp"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("mode: expected idle|record|autonomous|manual|stopped, got 'warp'"),
            std::string::npos)
      << bad.err;
  const Finished none = ctl({"mode", "idle"});
  EXPECT_EQ(none.code, 2) << "no car is running yet";
  EXPECT_NE(none.err.find("no car"), std::string::npos) << none.err;
}

TEST_F(CarProcess, RecordModeFollowsTheSimulatedCarAndIdleEndsIt) {
  start_car();
  // Recording starts from the estimate: on a loaded machine it can be uninitialised a while after
  // every device streams (refused, estimate_not_ready, at -j2 under ASan, 2026-12-21).
  ASSERT_TRUE(wait_until([&] { return fsae::test::estimate_ready(status()); }, kSlow * 20s))
      << ctl({"status"}).out;
  const Finished record = ctl({"mode", "record"});
  ASSERT_EQ(record.code, 0) << record.out << record.err;
  EXPECT_EQ(record.out.rfind("accepted", 0), 0U) << record.out;
  EXPECT_EQ(status()["car_mode"], "record");
  const nlohmann::json before = status();
  const double e0 = before["east_m"].get<double>(), n0 = before["north_m"].get<double>();
  // Move the simulated car 40 m; the estimate (GPS + IMU through the real processes) follows.
  const Finished moved = run({FSAE_SIM_BINARY, "ctl", "--run-dir", (dir_ / "sim").string(),
                              "teleport", std::to_string(e0 + 40.0), std::to_string(n0), "90"},
                             dir_);
  ASSERT_EQ(moved.code, 0) << moved.out << moved.err;
  double moved_m = 0;
  EXPECT_TRUE(wait_until(
      [&] {
        const nlohmann::json s = status();
        if (s.is_null() || s.is_discarded()) return false;
        moved_m = std::hypot(s["east_m"].get<double>() - e0, s["north_m"].get<double>() - n0);
        return moved_m > 20.0;
      },
      kSlow * 60s))
      << "the estimate moved only " << moved_m << " m";
  const Finished idle = ctl({"mode", "idle"});
  EXPECT_EQ(idle.code, 0) << idle.out << idle.err;
  EXPECT_EQ(status()["car_mode"], "idle");
  // A refusal comes back with its reason and exit 1.
  const Finished drive = ctl({"drive", "0", "0.5", "0"});
  EXPECT_EQ(drive.code, 1);
  EXPECT_NE(drive.out.find("not_in_this_mode"), std::string::npos) << drive.out;
}

TEST_F(CarProcess, LoadMapFillsTheOtherSlotEachTimeAndABadFileNeverReachesTheCar) {
  start_car();
  const Finished first = ctl({"load-map", "config/maps/example-loop.wyp"});
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  EXPECT_EQ(status()["map_generation"], 1);
  const Finished second = ctl({"load-map", "config/maps/example-legacy.wyp"});
  ASSERT_EQ(second.code, 0) << second.out << second.err;
  const nlohmann::json s = status();
  EXPECT_EQ(s["map_generation"], 2);
  const std::uint32_t legacy_waypoints = s["waypoints"];
  std::ofstream(dir_ / "bad.wyp") << "V,2\nnot a map\n";
  const Finished bad = ctl({"load-map", (dir_ / "bad.wyp").string()});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("load-map refused"), std::string::npos) << bad.err;
  EXPECT_EQ(status()["map_generation"], 2) << "the previous map is kept";
  EXPECT_EQ(status()["waypoints"], legacy_waypoints);
}

// A restarted watchdog creates a new segment; fsae-control notices it off the loop and writes
// its heartbeat there (tried before: the old control kept writing to the replaced segment).
TEST_F(CarProcess, FollowsARestartedWatchdogToItsNewSegment) {
  const std::string key = (dir_ / "heartbeat.key").string();
  safety::generate_key_file(key);
  const std::string safety_shm = "/fsae_safety_cartest_" + tag_;
  const std::vector<std::string> watchdog_args = {
      FSAE_WATCHDOG_BINARY,
      "--set",
      "watchdog.key_file=" + key,
      "--set",
      "watchdog.port=" + std::to_string(safety::test::free_udp_port()),
      "--set",
      "watchdog.bind_address=127.0.0.1",
      "--set",
      "watchdog.shm_name=" + safety_shm,
      "--set",
      "watchdog.fifo_priority=0",
      "--set",
      "watchdog.lock_memory=false",
      "--set",
      "drivers.gpio.shm_name=/fsae_gpio_cartest_" + tag_};
  Child watchdog = spawn(watchdog_args, (dir_ / "watchdog.log").string());
  std::vector<std::string> args = control_args(dir_ / "sim" / "devices.json");
  args.insert(args.end(), {"--safety-shm", safety_shm, "--set", "car.app.watchdog_poll_s=0.05"});
  control_ = spawn(args, (dir_ / "control.log").string());
  const auto fresh_status = [&] {
    const nlohmann::json s = status();
    return !s.is_null() && !s.is_discarded() && s["watchdog_state"] != 255;
  };
  ASSERT_TRUE(wait_until(fresh_status, kSlow * 40s)) << read_all(dir_ / "control.log");
  const auto beats = [&](const ipc::ShmObject<msg::SafetyShm>& shm) {
    msg::ControlHeartbeat hb{};
    (void)shm->control.try_load(hb);
    return hb.counter;
  };
  auto old = ipc::ShmObject<msg::SafetyShm>::attach(safety_shm);
  watchdog.kill_and_reap();  // its segment stays behind under the name, as after a crash
  EXPECT_TRUE(wait_until([&] { return !fresh_status(); }, kSlow * 10s))
      << "the dead watchdog's status must go stale";
  watchdog = spawn(watchdog_args, (dir_ / "watchdog.log").string());
  std::optional<ipc::ShmObject<msg::SafetyShm>> fresh;
  ASSERT_TRUE(wait_until(
      [&] {
        try {
          fresh.emplace(ipc::ShmObject<msg::SafetyShm>::attach(safety_shm));
        } catch (const ipc::ShmError&) {
          return false;
        }
        return fresh->segment().header().creator_pid == watchdog.pid;
      },
      kSlow * 10s))
      << "the restarted watchdog made no segment: " << read_all(dir_ / "watchdog.log");
  const std::uint64_t at_attach = beats(*fresh);
  EXPECT_TRUE(wait_until([&] { return beats(*fresh) > at_attach + 10; }, kSlow * 10s))
      << "no heartbeat in the new segment: " << read_all(dir_ / "control.log");
  const std::uint64_t old_beats = beats(old);
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(beats(old), old_beats) << "still beating into the replaced segment";
  EXPECT_TRUE(wait_until(fresh_status, kSlow * 10s));
  EXPECT_EQ(status()["driving_allowed"], false) << "not armed again: the car stays braked";
  control_.signal(SIGTERM);
  EXPECT_EQ(control_.wait_exit(), 0);
  EXPECT_NE(read_all(dir_ / "control.log").find("\"watchdog_attachments\": 2"), std::string::npos)
      << read_all(dir_ / "control.log");
  watchdog.kill_and_reap();
  ipc::ShmSegment::remove(safety_shm);
}

// A free TCP port on loopback for a simulator's lidar that a second simulator takes over.
int free_tcp_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  (void)::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  (void)::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

// The simulator dies under the running car: every link is a named degraded state (lost), and
// the lidar, whose address a second simulator takes over, is reopened with its start-up run
// again and streams once more.
TEST_F(CarProcess, ALostDeviceIsNamedAndReopenedWithItsStartUp) {
  const std::string port = std::to_string(free_tcp_port());
  const auto start_sim = [&](const std::string& name) {
    return spawn(
        {FSAE_SIM_BINARY, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
         (dir_ / name).string(), "--lidar-port", port, "--duration", "600", "--rt-priority", "0",
         "--set", "drivers.gpio.shm_name=/fsae_gpio_cartest_" + name + tag_},
        (dir_ / (name + ".log")).string());
  };
  Child first = start_sim("sim1");
  ASSERT_TRUE(wait_until([&] { return fs::exists(dir_ / "sim1" / "devices.json"); }, kSlow * 20s));
  control_ = spawn(control_args(dir_ / "sim1" / "devices.json"), (dir_ / "control.log").string());
  const auto health = [&](const char* device) -> std::string {
    const nlohmann::json s = status();
    if (s.is_null() || s.is_discarded()) return "";
    return s["device_health"][device];
  };
  ASSERT_TRUE(wait_until([&] { return health("lidar") == "streaming"; }, kSlow * 40s))
      << read_all(dir_ / "control.log");
  first.kill_and_reap();
  EXPECT_TRUE(wait_until([&] { return health("lidar") == "lost"; }, kSlow * 10s))
      << health("lidar");
  EXPECT_TRUE(wait_until([&] { return health("imu") == "lost"; }, kSlow * 10s)) << health("imu");
  Child second = start_sim("sim2");
  EXPECT_TRUE(wait_until([&] { return health("lidar") == "streaming"; }, kSlow * 30s))
      << "the lidar was not reopened: " << health("lidar") << "\n"
      << read_all(dir_ / "control.log");
  control_.signal(SIGTERM);
  EXPECT_EQ(control_.wait_exit(), 0);
  const std::string log = read_all(dir_ / "control.log");
  const nlohmann::json report = nlohmann::json::parse(log.substr(log.find("{\n")), nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << log;
  EXPECT_GE(report["devices"]["lidar"]["reconnects"].get<int>(), 1);
  EXPECT_GE(report["devices"]["lidar"]["startups_rerun"].get<int>(), 1);
  second.kill_and_reap();
}

// A watchdog segment of another layout (a watchdog of another version) is refused at start-up
// with both versions named, before any device is touched.
TEST(CarProcessStartUp, AWatchdogSegmentOfAnotherLayoutIsRefusedNamingBothVersions) {
  const std::string tag = std::to_string(::getpid());
  const std::string name = "/fsae_safety_other_layout_" + tag;
  constexpr std::uint32_t kOther = msg::SafetyShm::kLayoutVersion + 1;
  ipc::ShmSegment other = ipc::ShmSegment::create(
      name, {kOther, sizeof(msg::SafetyShm), alignof(msg::SafetyShm)}, ipc::IfExists::replace);
  other.publish();
  const fs::path dir = fs::temp_directory_path() / ("fsae-car-layout-" + tag);
  fs::create_directories(dir);
  const Finished r = run({FSAE_CONTROL_BINARY, "--safety-shm", name, "--set",
                          "car.app.control_shm_name=/fsae_control_layout_" + tag},
                         dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("expected " + std::to_string(msg::SafetyShm::kLayoutVersion) + ", found " +
                       std::to_string(kOther)),
            std::string::npos)
      << r.err;
  ipc::ShmSegment::remove(name);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fsae::car
