#pragma once
// fsae-watchdog's cycle in-process against real I/O: a simulated GPIO bank (the hardware side
// is this test), a real UDP socket on loopback with a base station on another, and the real
// shared-memory segment. Time is passed to cycle(), so timelines are still scripted.
#include <unistd.h>

#include <atomic>
#include <memory>
#include <string>

#include "drivers/gpio/gpio_params.hpp"
#include "drivers/gpio/gpio_sim.hpp"
#include "ipc/shm_segment.hpp"
#include "msg/safety_segment.hpp"
#include "safety/link/udp_socket.hpp"
#include "safety/link_peers.hpp"
#include "safety/safety_params.hpp"
#include "safety/watchdog/watchdog.hpp"
#include "tests/safety/fast_arming.hpp"
#include "tests/safety/link_rig.hpp"
#include "tests/safety/sim_lines.hpp"

namespace fsae::safety::test {

// An ideal safety hardware: drive power and brake read back as the supervisor's lines ask.
inline void mirror_sense_lines(drivers::gpio::SimHardware& hw) {
  (void)hw.drive(Lines::power_sense, hw.active(Lines::relay));
  (void)hw.drive(Lines::brake_sense, !hw.active(Lines::brake_release));
}

struct WatchdogRig {
  std::string gpio_name = unique_name("gpio");
  std::string shm_name = unique_name("safety");
  drivers::gpio::GpioParams gpio = [this] {
    auto g = drivers::gpio::gpio_section().defaults();
    g.shm_name = gpio_name;
    return g;
  }();
  WatchdogParams params = [] {
    auto p = watchdog_section().defaults();
    p.car_id = static_cast<int>(kCarId);
    p.link_max_age_s = 0.15;
    return p;
  }();
  drivers::gpio::SimHardware hw = drivers::gpio::create_sim_hardware(gpio);
  drivers::gpio::SimChip chip{gpio_name};
  ipc::ShmObject<msg::SafetyShm> shm =
      ipc::ShmObject<msg::SafetyShm>::create(shm_name, ipc::IfExists::replace);
  LinkKey key = test_key();
  UdpSocket car_socket{"127.0.0.1", 0};
  UdpSocket base_socket{"127.0.0.1", 0};
  UdpPeer car_addr;
  BaseLink base{key, kCarId, kBaseSession};
  std::unique_ptr<Watchdog> wd;
  std::int64_t now = 1'000'000'000;
  std::uint64_t counter = 0;
  bool control_alive = true;
  std::uint16_t base_flags = flags::arm_enable;  // what the base sends unless told otherwise
  // The sense lines follow the relay and the brake release before each cycle (an ideal
  // hardware); false leaves them where a test put them.
  bool mirror_hardware = true;

  // sense_wired: read back the sense lines (their own tests); the other tests script cycles
  // directly and leave them unconfigured, as on a car without sense wiring.
  explicit WatchdogRig(SupervisorConfig config = fast_config(), bool sense_wired = false) {
    if (!sense_wired) {
      params.drive_power_sense_line = "";
      params.brake_sense_line = "";
    }
    (void)crypto_init();
    // The panel switches are active-low: high = released.
    (void)hw.drive(Lines::estop, true);
    (void)hw.drive(Lines::arm, true);
    (void)hw.drive(Lines::throttle, true);
    car_addr.addr = make_address("127.0.0.1", car_socket.port());
    car_addr.valid = true;
    wd = std::make_unique<Watchdog>(config, params, gpio, key, 0xCA7, car_socket, chip, *shm);
  }
  ~WatchdogRig() {
    wd.reset();
    ipc::ShmSegment::remove(shm_name);
    drivers::gpio::SimHardware::remove(gpio_name);
  }

  void write_control() {
    msg::ControlHeartbeat hb{};
    hb.version = msg::ControlHeartbeat::kVersion;
    hb.pid = ::getpid();
    hb.counter = ++counter;
    hb.stamp_ns = now;
    shm->control.store(hb);
  }
  void send(const Bytes& b) { ASSERT_TRUE(base_socket.send_to(car_addr, b)); }
  void heartbeat(std::uint16_t f) {
    Bytes b{};
    base.heartbeat(now, f, b);
    send(b);
  }
  void stop() {
    Bytes b{};
    base.stop(now, b);
    send(b);
  }
  // Reads every status reply waiting for the base.
  int pump_status() {
    int n = 0;
    std::array<std::uint8_t, kDatagramBytes + 1> buf{};
    UdpPeer from;
    std::size_t len = 0;
    while (base_socket.try_receive(buf, from, len)) {
      if (base.accept_status(std::span(buf.data(), std::min(len, buf.size())), now) ==
          StatusResult::accepted) {
        ++n;
      }
    }
    return n;
  }
  // One watchdog cycle dt after the last; control and base station act first.
  void cycle(std::int64_t dt) { cycle_with(dt, base_flags); }
  void cycle_with(std::int64_t dt, std::uint16_t f) {
    now += dt;
    if (control_alive) write_control();
    if (mirror_hardware) mirror_sense_lines(hw);
    heartbeat(f);
    wd->cycle(now);
    (void)pump_status();
  }
  State state() const { return wd->supervisor().state().state; }
  // The brake is applied unless the release line is active (drivers/gpio/gpio_params.cpp).
  bool brake() const { return !hw.active(Lines::brake_release); }
  bool relay() const { return hw.active(Lines::relay); }
  void press(std::size_t line, bool pressed) { (void)hw.drive(line, !pressed); }

  // Walks the arming sequence on the simulated panel into Ready, then Driving.
  void to_driving() {
    const std::int64_t ms = 1'000'000;
    for (int i = 0; i < 5; ++i) cycle(5 * ms);
    press(Lines::arm, true);
    for (int i = 0; i < 50 && wd->supervisor().state().arm_step != ArmStep::wait_release; ++i) {
      cycle(5 * ms);
    }
    press(Lines::arm, false);
    for (int i = 0; i < 50 && state() != State::ready; ++i) cycle(5 * ms);
    for (int i = 0; i < 1001; ++i) cycle(5 * ms);  // 5 s in Ready
    base_flags = flags::arm_enable | flags::go;
    cycle(5 * ms);
  }
};

}  // namespace fsae::safety::test
