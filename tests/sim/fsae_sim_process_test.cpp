// fsae-sim as a process: every device read through our own drivers over the same kind of link
// the car uses (ptys opened as serial ports, TCP for the IBEO, the shared-memory GPIO bank),
// and the control socket. Timing bounds are loose: the VM is shared.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "drivers/gpio/gpio_sim.hpp"
#include "drivers/ibeo/ibeo_commands.hpp"
#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/reader/mtk_configure.hpp"
#include "drivers/transport/serial_port.hpp"
#include "drivers/transport/stream_link.hpp"
#include "drivers/transport/tcp_client.hpp"
#include "drivers/xsens/xsens_configurator.hpp"
#include "drivers/xsens/xsens_params.hpp"
#include "drivers/xsens/xsens_parser.hpp"
#include "rt/clock.hpp"
#include "sim/app/ctl_socket.hpp"
#include "sim/devices/geodesy.hpp"

extern char** environ;

namespace fsae::sim {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class FsaeSim : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string tag = std::to_string(::getpid());
    dir_ = fs::temp_directory_path() / ("fsae-sim-test-" + tag);
    fs::remove_all(dir_);
    shm_ = "/fsae_sim_test_" + tag;
    std::vector<std::string> args = {FSAE_SIM_BINARY,
                                     "--scenario",
                                     "config/scenarios/curb-road.toml",
                                     "--run-dir",
                                     dir_.string(),
                                     "--lidar-port",
                                     "0",
                                     "--duration",
                                     "60",
                                     "--rt-priority",
                                     "0",
                                     "--set",
                                     "drivers.gpio.shm_name=" + shm_};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ASSERT_EQ(posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ), 0);
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (!fs::exists(dir_ / "devices.json") && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(20ms);
    }
    ASSERT_TRUE(fs::exists(dir_ / "devices.json")) << "fsae-sim did not come up";
    std::ifstream(dir_ / "devices.json") >> devices_;
  }
  void TearDown() override {
    if (pid_ > 0) {
      try {
        (void)app::ctl_request_blocking((dir_ / "ctl.sock").string(), {"quit"});
      } catch (const std::exception&) {
        ::kill(pid_, SIGTERM);
      }
      int status = 0;
      for (int i = 0; i < 200 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i) {
        std::this_thread::sleep_for(10ms);
      }
      if (::waitpid(pid_, &status, WNOHANG) == 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
      }
    }
    fs::remove_all(dir_);
  }
  std::string ctl(const std::vector<std::string>& words) {
    return app::ctl_request_blocking((dir_ / "ctl.sock").string(), words);
  }
  std::unique_ptr<drivers::StreamLink> serial(const char* key) {
    const std::string path = devices_[key];
    auto link = std::make_unique<drivers::StreamLink>(
        key,
        [path](std::string& error) {
          return drivers::open_serial_port({path, 115200, true}, error);
        },
        drivers::BackoffParams{});
    EXPECT_TRUE(link->open_blocking()) << link->last_error();
    return link;
  }
  // The latest truth row (east, north) from the CSV.
  std::pair<double, double> truth_position() {
    std::ifstream in(devices_["truth_csv"].get<std::string>());
    std::string line, last;
    while (std::getline(in, line)) {
      if (!line.empty()) last = line;
    }
    std::stringstream s(last);
    std::string t, e, n;
    std::getline(s, t, ',');
    std::getline(s, e, ',');
    std::getline(s, n, ',');
    return {std::stod(e), std::stod(n)};
  }

  fs::path dir_;
  std::string shm_;
  pid_t pid_ = -1;
  nlohmann::json devices_;
};

TEST_F(FsaeSim, DevicesJsonNamesEveryDevice) {
  for (const char* key : {"gps_tty", "imu_tty", "lowlevel_tty", "lidar_port", "gpio_shm",
                          "truth_csv", "ctl_socket"}) {
    EXPECT_TRUE(devices_.contains(key)) << key;
  }
  EXPECT_EQ(devices_["gpio_shm"], shm_);
  EXPECT_TRUE(fs::exists(devices_["gps_tty"].get<std::string>()));
}

TEST_F(FsaeSim, GpsOnItsPtyTakesPmtk220AndDecodesNearTruth) {
  auto link = serial("gps_tty");
  drivers::nmea::Parser parser;
  const auto r = drivers::configure_mtk_rate_blocking(*link, parser, 100, 500, 3);
  ASSERT_TRUE(r.ok) << r.error;
  int rmc = 0;
  drivers::nmea::Gga gga;
  const std::int64_t end = rt::monotonic_now_ns() + 2'000'000'000;
  std::uint8_t buf[512];
  while (rt::monotonic_now_ns() < end) {
    const auto rr = link->read_blocking(buf, 100);
    if (rr.status != drivers::ReadStatus::data) continue;
    parser.feed(std::span(buf, rr.bytes), [&](const auto& m) {
      using T = std::decay_t<decltype(m)>;
      if constexpr (std::is_same_v<T, drivers::nmea::Rmc>) ++rmc;
      if constexpr (std::is_same_v<T, drivers::nmea::Gga>) gga = m;
    });
  }
  EXPECT_GT(rmc, 12);  // 10 Hz for 2 s, loosely
  EXPECT_LT(rmc, 28);
  ASSERT_TRUE(gga.has_position);
  const Datum datum(-31.980569, 115.817807, 20.0);
  double e = 0, n = 0, u = 0;
  datum.to_enu({gga.lat_deg, gga.lon_deg, 0}, e, n, u);
  const auto [te, tn] = truth_position();
  EXPECT_NEAR(e, te, 6.0);  // consumer profile: ~1.2 m per axis
  EXPECT_NEAR(n, tn, 6.0);
  // An outage from the control socket: the receiver reports no fix.
  ASSERT_EQ(ctl({"gps-outage", "5"}), "ok");
  int invalid = 0;
  const std::int64_t end2 = rt::monotonic_now_ns() + 1'000'000'000;
  while (rt::monotonic_now_ns() < end2) {
    const auto rr = link->read_blocking(buf, 100);
    if (rr.status != drivers::ReadStatus::data) continue;
    parser.feed(std::span(buf, rr.bytes), [&](const auto& m) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, drivers::nmea::Rmc>) {
        if (!m.valid && !m.has_position) ++invalid;
      }
    });
  }
  EXPECT_GT(invalid, 3);
}

TEST_F(FsaeSim, LowLevelResetsOnOpenAcksAndLatchesOnSilence) {
  auto link = serial("lowlevel_tty");
  drivers::lowlevel::Parser parser;
  int boots = 0, acks = 0;
  std::vector<int> errors;
  const auto pump = [&](int ms) {
    std::uint8_t buf[512];
    const auto rr = link->read_blocking(buf, ms);
    if (rr.status != drivers::ReadStatus::data) return;
    parser.feed(std::span(buf, rr.bytes), [&](const auto& m) {
      using T = std::decay_t<decltype(m)>;
      if constexpr (std::is_same_v<T, drivers::lowlevel::Booted>) ++boots;
      if constexpr (std::is_same_v<T, drivers::lowlevel::Ack>) ++acks;
      if constexpr (std::is_same_v<T, drivers::lowlevel::ErrorReport>)
        errors.push_back(int(m.code));
    });
  };
  for (int i = 0; i < 30 && boots == 0; ++i) pump(100);
  ASSERT_EQ(boots, 1) << "no 'Finished booting' after opening the port";
  char frame[drivers::lowlevel::kMaxFrameBytes];
  for (int i = 0; i < 20; ++i) {
    const auto enc = drivers::lowlevel::encode_frame({10, 50, 0}, frame);
    ASSERT_TRUE(link->write_all_blocking(
        std::span(reinterpret_cast<const std::uint8_t*>(frame), enc.size), 100));
    pump(50);
  }
  EXPECT_GT(acks, 40);                    // 3 per frame
  for (int i = 0; i < 20; ++i) pump(50);  // silence: > 500 ms
  ASSERT_GE(errors.size(), 2u);
  EXPECT_EQ(errors[0], 5);
  EXPECT_EQ(errors[1], 1);
  EXPECT_EQ(ctl({"lowlevel-fault", "sensor", "on"}), "ok");
  for (int i = 0; i < 10; ++i) pump(50);
  EXPECT_NE(std::find(errors.begin(), errors.end(), 6), errors.end());  // ER6 via ctl
}

TEST_F(FsaeSim, ImuIsConfiguredByOurConfiguratorAndStreams) {
  auto link = serial("imu_tty");
  const auto setup = drivers::xsens::make_device_setup(drivers::xsens::xsens_params().defaults());
  drivers::xsens::XsensConfigurator cfg(setup, {});
  drivers::xsens::XsensParser parser({setup.legacy, drivers::xsens::kMaxPayloadCapacity});
  int samples = 0;
  cfg.start(rt::monotonic_now_ns());
  const std::int64_t end = rt::monotonic_now_ns() + 4'000'000'000;
  std::uint8_t buf[1024];
  std::int64_t done_at = 0;
  while (rt::monotonic_now_ns() < end &&
         (done_at == 0 || rt::monotonic_now_ns() < done_at + 1'000'000'000)) {
    while (auto f = cfg.poll(rt::monotonic_now_ns()))
      ASSERT_TRUE(link->write_all_blocking(f->span(), 100));
    const auto rr = link->read_blocking(buf, 20);
    if (rr.status == drivers::ReadStatus::data) {
      parser.feed(std::span(buf, rr.bytes), [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, drivers::xsens::XsensReply>)
          cfg.on_reply(m, rt::monotonic_now_ns());
        if constexpr (std::is_same_v<T, drivers::xsens::XsensData>) {
          if (cfg.done()) ++samples;
        }
      });
    }
    if (cfg.done() && done_at == 0) done_at = rt::monotonic_now_ns();
    ASSERT_FALSE(cfg.failed()) << cfg.error();
  }
  ASSERT_TRUE(cfg.done());
  EXPECT_GT(samples, 60);  // 100 Hz for 1 s, loosely
  EXPECT_LT(samples, 140);
}

TEST_F(FsaeSim, LidarServesScansOverTcpAndTakesTheFrequencyCommand) {
  std::string error;
  const int fd = drivers::connect_tcp(
      {"127.0.0.1", static_cast<std::uint16_t>(devices_["lidar_port"].get<int>()), 1000}, error);
  ASSERT_GE(fd, 0) << error;
  drivers::StreamLink link("lidar", [fd](std::string&) { return fd; }, {});
  ASSERT_TRUE(link.open_blocking());
  drivers::ibeo::IbeoParser parser;
  int scans = 0, replies = 0, objects = 0;
  std::uint32_t points = 0;
  const auto run = [&](std::int64_t ms) {
    const std::int64_t end = rt::monotonic_now_ns() + ms * 1'000'000;
    std::vector<std::uint8_t> buf(65536);
    while (rt::monotonic_now_ns() < end) {
      const auto rr = link.read_blocking(buf, 50);
      if (rr.status != drivers::ReadStatus::data) continue;
      parser.feed(std::span(buf.data(), rr.bytes), [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, drivers::ibeo::IbeoScan>) ++scans, points = m.point_count;
        if constexpr (std::is_same_v<T, drivers::ibeo::IbeoCommandReply>)
          replies += m.failed ? 0 : 1;
        if constexpr (std::is_same_v<T, drivers::ibeo::IbeoObjectList>) ++objects;
      });
    }
  };
  run(1000);
  EXPECT_GT(scans, 6);  // 12.5 Hz
  EXPECT_LT(scans, 19);
  EXPECT_GT(points, 1000u);
  EXPECT_EQ(objects, scans);
  const auto cmd = drivers::ibeo::make_set_scan_frequency(drivers::ibeo::ScanFrequency::hz_50, 0);
  ASSERT_TRUE(link.write_all_blocking(cmd.view(), 100));
  scans = 0;
  run(1000);
  EXPECT_EQ(replies, 1);
  EXPECT_GT(scans, 30);                                                         // 50 Hz
  ASSERT_EQ(ctl({"lidar-error", "0", "1", "0", "1.5"}).rfind("error", 0), 0u);  // not whole
  ASSERT_EQ(ctl({"lidar-error", "0", "1", "0", "0x10"}), "ok");  // hex reads naturally
  int warnings = 0;
  std::vector<std::uint8_t> buf(65536);
  const std::int64_t end = rt::monotonic_now_ns() + 500'000'000;
  while (rt::monotonic_now_ns() < end && warnings == 0) {
    const auto rr = link.read_blocking(buf, 50);
    if (rr.status != drivers::ReadStatus::data) continue;
    parser.feed(std::span(buf.data(), rr.bytes), [&](const auto& m) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, drivers::ibeo::IbeoErrorWarning>) {
        EXPECT_EQ(m.error_register_2, 1);  // "no scan data"
        EXPECT_EQ(m.warning_register_2, 16);
        ++warnings;
      }
    });
  }
  EXPECT_EQ(warnings, 1);
}

TEST_F(FsaeSim, SafetyLinesOnTheGpioBankAndTheControlSocket) {
  drivers::gpio::SimChip chip(shm_, 2000ms);
  using drivers::gpio::Direction;
  const auto alive = chip.request({"alive", -1, Direction::output, false, false, "test"});
  const auto relay = chip.request({"trip_relay", -1, Direction::output, false, true, "test"});
  const auto arm = chip.request({"arm_button", -1, Direction::input, true, false, "test"});
  const auto estop = chip.request({"dash_estop", -1, Direction::input, true, false, "test"});
  bool level = false;
  const auto toggle_for = [&](int ms) {
    for (int i = 0; i < ms / 10; ++i) {
      level = !level;
      ASSERT_TRUE(chip.set(alive, level));
      std::this_thread::sleep_for(10ms);
    }
  };
  EXPECT_EQ(chip.get(relay), true);  // requested closed
  toggle_for(300);
  EXPECT_NE(ctl({"status"}).find("\"drive_power\":true"), std::string::npos) << ctl({"status"});
  std::this_thread::sleep_for(400ms);  // the supervisor "hangs": no toggles
  const std::string tripped = ctl({"status"});
  EXPECT_NE(tripped.find("\"watchdog_tripped\":true"), std::string::npos) << tripped;
  EXPECT_NE(tripped.find("\"drive_power\":false"), std::string::npos) << tripped;
  EXPECT_EQ(chip.get(arm), false);
  EXPECT_EQ(ctl({"arm", "0.5"}), "ok");
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(chip.get(arm), true);
  std::this_thread::sleep_for(700ms);
  EXPECT_EQ(chip.get(arm), false);
  EXPECT_EQ(ctl({"estop", "press"}), "ok");
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(chip.get(estop), true);
  EXPECT_EQ(ctl({"gps-outage", "2"}), "ok");
  EXPECT_EQ(ctl({"teleport", "0", "20", "0"}), "ok");
  EXPECT_EQ(ctl({"teleport", "0", "x", "0"}).rfind("error: north_m 'x' is not a number", 0), 0u);
  EXPECT_EQ(ctl({"warp"}).rfind("error: unknown command 'warp'", 0), 0u);
  EXPECT_EQ(ctl({"arm", "-1"}).rfind("error", 0), 0u);
  EXPECT_EQ(ctl({"lowlevel-fault", "wheel", "on"}).rfind("error: unknown command", 0), 0u);
}

TEST_F(FsaeSim, APersonAtTheWheelThroughTheControlSocket) {
  EXPECT_EQ(ctl({"driver", "on", "-3"}), "error: driver: speed -3 m/s is out of range (0, 15] m/s");
  EXPECT_EQ(ctl({"driver", "on", "x"}), "error: driver: speed 'x' is not a number (m/s)");
  EXPECT_EQ(ctl({"driver", "sideways"}),
            "error: driver: expected 'on SPEED_MPS' or 'off', got 'sideways'");
  EXPECT_EQ(nlohmann::json::parse(ctl({"status"}))["driver"], "away");
  ASSERT_EQ(ctl({"driver", "on", "5"}), "ok");
  std::this_thread::sleep_for(300ms);
  auto st = nlohmann::json::parse(ctl({"status"}));
  EXPECT_EQ(st["driver"], "driving");
  EXPECT_EQ(st["driver_speed_mps"], 5.0);
  // Nobody drives the supervisor's lines here: no drive power, brake applied, so the person
  // cannot move the car (the safety hardware still applies).
  EXPECT_EQ(st["drive_power"], false);
  EXPECT_EQ(st["brake_applied"], true);
  EXPECT_EQ(st["speed_mps"], 0.0);
  ASSERT_EQ(ctl({"driver", "off"}), "ok");
  std::string driver;
  for (int i = 0; i < 100 && driver != "away"; ++i) {
    driver = nlohmann::json::parse(ctl({"status"}))["driver"];
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_EQ(driver, "away");  // already at a standstill: let go at once
}

TEST_F(FsaeSim, TruthCsvAtOneHundredHertz) {
  std::this_thread::sleep_for(1000ms);
  ASSERT_EQ(ctl({"quit"}), "ok");
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream in(devices_["truth_csv"].get<std::string>());
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time_s,east_m,north_m,up_m,lat_deg,lon_deg", 0), 0u);
  // Simulated time, not wall time: every row exactly 10 ms after the one before.
  int rows = 0;
  double last = -0.01;
  for (std::string line; std::getline(in, line); ++rows) {
    const double t = std::stod(line.substr(0, line.find(',')));
    EXPECT_NEAR(t - last, 0.01, 1e-6) << line;
    last = t;
  }
  EXPECT_GT(rows, 20);
  EXPECT_TRUE(fs::exists(dir_ / "pacing.txt"));
}

}  // namespace
}  // namespace fsae::sim
