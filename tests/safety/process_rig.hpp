#pragma once
// Real processes on loopback: fsae-watchdog and fsae-basestation (the built binaries), the
// control heartbeat from either a stand-in (a child writing the segment at 1 kHz, which can
// also freeze its counter) or fsae-control's own loop, and this test as the safety hardware
// (the simulated GPIO banks of the car and of the base-station PC).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "drivers/gpio/gpio_params.hpp"
#include "drivers/gpio/gpio_sim.hpp"
#include "ipc/shm_segment.hpp"
#include "msg/safety_segment.hpp"
#include "rt/clock.hpp"
#include "safety/link/key_file.hpp"
#include "safety/link/udp_socket.hpp"
#include "safety/supervisor.hpp"
#include "tests/safety/fast_arming.hpp"
#include "tests/safety/processes.hpp"
#include "tests/safety/watchdog_rig.hpp"
#include "tests/support/relaxed_timeouts.hpp"

namespace fsae::safety::test {

struct ProcessRig {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fsae_safety_proc_" + std::to_string(::getpid()) +
                                                "_" + std::to_string(rt::monotonic_now_ns()));
  std::string key = (dir / "heartbeat.key").string();
  std::string log = (dir / "log.txt").string();
  std::string car_gpio = unique_name("cargpio");
  std::string base_gpio = unique_name("basegpio");
  std::string shm_name = unique_name("safety");
  int port = free_udp_port();
  drivers::gpio::GpioParams car_gpio_params = [this] {
    auto g = drivers::gpio::gpio_section().defaults();
    g.shm_name = car_gpio;
    return g;
  }();
  drivers::gpio::SimHardware car = drivers::gpio::create_sim_hardware(car_gpio_params);
  drivers::gpio::GpioParams base_gpio_params = [this] {
    auto g = drivers::gpio::gpio_section().defaults();
    g.shm_name = base_gpio;
    g.lines = "stop_button=in:0:active_low";
    return g;
  }();
  drivers::gpio::SimHardware base_hw = drivers::gpio::create_sim_hardware(base_gpio_params);
  Child watchdog, control, base;
  std::optional<ipc::ShmObject<msg::SafetyShm>> shm;
  // The car's sense lines follow the watchdog's relay and brake lines every millisecond.
  std::atomic<bool> hardware_stop{false};
  std::thread hardware{[this] {
    while (!hardware_stop.load()) {
      mirror_sense_lines(car);
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }};

  ProcessRig() {
    std::filesystem::create_directories(dir);
    generate_key_file(key);
    (void)car.drive(Lines::estop, true);
    (void)car.drive(Lines::arm, true);
    (void)car.drive(Lines::throttle, true);
    (void)base_hw.drive(0, true);  // stop button released
  }
  ~ProcessRig() {
    hardware_stop.store(true);
    hardware.join();
    base.kill_and_reap();
    control.kill_and_reap();
    watchdog.kill_and_reap();
    shm.reset();
    ipc::ShmSegment::remove(shm_name);
    drivers::gpio::SimHardware::remove(car_gpio);
    drivers::gpio::SimHardware::remove(base_gpio);
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  // The brake is applied unless the release line is active (drivers/gpio/gpio_params.cpp).
  bool brake() const { return !car.active(Lines::brake_release); }
  std::string log_text() const {
    std::string s;
    if (FILE* f = std::fopen(log.c_str(), "r")) {
      char buf[4096];
      std::size_t n = 0;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
      std::fclose(f);
    }
    return s;
  }
  std::vector<std::string> watchdog_args(std::vector<std::string> extra = {}) const {
    std::vector<std::string> a = {FSAE_WATCHDOG_BIN,
                                  "--set",
                                  "watchdog.key_file=" + key,
                                  "--set",
                                  "watchdog.port=" + std::to_string(port),
                                  "--set",
                                  "watchdog.bind_address=127.0.0.1",
                                  "--set",
                                  "watchdog.car_id=7",
                                  "--set",
                                  "watchdog.shm_name=" + shm_name,
                                  "--set",
                                  "watchdog.fifo_priority=0",
                                  "--set",
                                  "watchdog.lock_memory=false",
                                  "--set",
                                  "drivers.gpio.shm_name=" + car_gpio};
    const std::vector<std::string> fast = fast_arming_args();
    a.insert(a.end(), fast.begin(), fast.end());
    // These tests tell trips and their reasons apart; they do not time the control timeout or
    // the read-back debounce (scripts/fault-inject and the full mission do), so they run with
    // the whole-car tests' relaxed ones: with the shipped 30 ms, a stand-in's heartbeat late on
    // a loaded machine tripped control_frozen before the trip under test (CI under ASan,
    // 2026-12-21; ASan integration suite at -j2, 2026-12-21).
    for (const std::string& kv : fsae::test::relaxed_timeout_sets("fsae-watchdog")) {
      a.insert(a.end(), {"--set", kv});
    }
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  std::vector<std::string> base_args(std::vector<std::string> extra = {}) const {
    std::vector<std::string> a = {FSAE_BASESTATION_BIN,
                                  "--set",
                                  "basestation.key_file=" + key,
                                  "--set",
                                  "basestation.car_address=127.0.0.1",
                                  "--set",
                                  "basestation.car_port=" + std::to_string(port),
                                  "--set",
                                  "basestation.car_id=7",
                                  "--set",
                                  "basestation.bind_address=127.0.0.1",
                                  "--set",
                                  "drivers.gpio.shm_name=" + base_gpio,
                                  "--set",
                                  "drivers.gpio.lines=stop_button=in:0:active_low"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  // Extra fsae-watchdog options for one test (start_all passes them).
  std::vector<std::string> watchdog_extra;
  void start_all(ControlWriter writer = ControlWriter::standin) {
    watchdog = spawn(watchdog_args(watchdog_extra), log);
    shm.emplace(ipc::ShmObject<msg::SafetyShm>::attach(shm_name, std::chrono::seconds(5)));
    control = spawn_control(writer,
                            writer == ControlWriter::standin ? FSAE_STANDIN_BIN : FSAE_CONTROL_BIN,
                            shm_name, log);
    base = spawn(base_args({"--set", "basestation.stop_line=stop_button", "--no-ui"}), log, true);
    (void)base.type("Ay");  // arm permission
  }
  msg::WatchdogStatus status() const {
    msg::WatchdogStatus s{};
    (void)(*shm)->watchdog.try_load(s);
    return s;
  }
  State state() const { return static_cast<State>(status().state); }
  // Arms on the simulated panel and waits for Ready.
  bool arm_to_ready() {
    if (!wait_until([&] {
          const msg::WatchdogStatus s = status();
          return s.cycles > 0 && s.causes == 0;
        })) {
      return false;
    }
    (void)car.drive(Lines::arm, false);  // press
    if (!wait_until(
            [&] { return static_cast<ArmStep>(status().arm_step) == ArmStep::wait_release; })) {
      return false;
    }
    (void)car.drive(Lines::arm, true);
    return wait_until([&] { return state() == State::ready; });
  }
};

}  // namespace fsae::safety::test
