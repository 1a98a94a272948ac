#pragma once
// The fault-injection bench: fsae-watchdog, fsae-basestation (through the UDP proxy) and a
// control-heartbeat writer (the stand-in, or fsae-control itself) as real processes; this process
// is the safety hardware (the simulated GPIO banks, with sim::SafetyHardware's external watchdog on
// the alive line).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "drivers/gpio/gpio_params.hpp"
#include "drivers/gpio/gpio_sim.hpp"
#include "safety/supervisor.hpp"
#include "sim/world/safety_hardware.hpp"
#include "tests/safety/fault_inject/udp_proxy.hpp"
#include "tests/safety/processes.hpp"
#include "tests/safety/sim_lines.hpp"

namespace fsae::safety::test {

struct BenchPaths {
  std::string watchdog_bin;
  std::string basestation_bin;
  std::string standin_bin;
  std::string control_bin;  // fsae-control; "" = only the stand-in
};

class Bench {
 public:
  Bench(const BenchPaths& paths, std::uint64_t seed);
  ~Bench();

  // Steps the hardware model from the bank's lines; call often (every wait does).
  void pump();
  // Waits (pumping) until pred() or the limit; returns false on timeout.
  template <class Pred>
  bool wait(Pred pred, double limit_s) {
    const std::int64_t end = rt::monotonic_now_ns() + static_cast<std::int64_t>(limit_s * 1e9);
    while (!pred()) {
      if (rt::monotonic_now_ns() > end) return false;
      pump();
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    pump();
    return true;
  }
  void sleep(double s) {
    (void)wait([] { return false; }, s);
  }

  [[nodiscard]] msg::WatchdogStatus status() const;
  [[nodiscard]] State state() const { return static_cast<State>(status().state); }
  [[nodiscard]] bool relay() const { return car_.active(Lines::relay); }
  // The supervisor's command: the brake_release line not active.
  [[nodiscard]] bool brake() const { return !car_.active(Lines::brake_release); }
  // What the simulated hardware did (brakes also on a stale or tripped external watchdog).
  [[nodiscard]] bool brake_applied() const { return hw_.brake_applied(); }
  [[nodiscard]] std::int64_t brake_applied_since_ns() const { return hw_.brake_applied_since_ns(); }
  [[nodiscard]] bool drive_power() const { return hw_.drive_power(); }

  // From whatever state: link and control healthy, reset if needed, arm into Ready. On
  // failure setup_error() says where and what the watchdog reported.
  bool to_ready();
  [[nodiscard]] const std::string& setup_error() const { return setup_error_; }
  // "state emergency, trip control_frozen, causes 0x0": for notes.
  [[nodiscard]] std::string describe() const;
  // Set-up's last step: stays s in Ready, and says so if something tripped the car meanwhile.
  bool settle_in_ready(double s);
  bool set_go(bool on);
  bool leave_ready();  // trips with the dash e-stop (released again), so to_ready re-arms
  bool to_driving();   // to_ready, then the 5 s ready delay and a fresh GO
  void press_stop_button(bool pressed) { (void)base_gpio_.drive(0, !pressed); }
  void press(std::size_t line, bool pressed) { (void)car_.drive(line, !pressed); }
  bool type(const std::string& keys) { return base_.type(keys); }

  void signal_control(int sig) { control_.signal(sig); }
  void restart_control();
  // Replaces the control process with the given writer (started and writing on return).
  void use_control(ControlWriter writer);
  void kill_watchdog() { watchdog_.signal(SIGKILL); }
  void signal_watchdog(int sig) { watchdog_.signal(sig); }
  void restart_watchdog();  // and the control stand-in, which maps the new segment
  UdpProxy& proxy() { return *proxy_; }
  [[nodiscard]] std::string log_tail() const;

 private:
  void start_watchdog();
  void clear_stop();
  void spawn_control();

  BenchPaths paths_;
  std::filesystem::path dir_;
  std::string key_, log_, car_gpio_, base_gpio_name_, shm_name_;
  int watchdog_port_;
  drivers::gpio::GpioParams car_params_, base_params_;
  drivers::gpio::SimHardware car_, base_gpio_;
  sim::SafetyHardware hw_;
  std::unique_ptr<UdpProxy> proxy_;
  std::optional<ipc::ShmObject<msg::SafetyShm>> shm_;
  Child watchdog_, control_, base_;
  ControlWriter writer_ = ControlWriter::standin;
  bool go_ = false;
  std::string setup_error_;
  std::uint64_t alive_changes_ = 0;  // the alive line's change count at the last pump
  bool alive_edge_level_ = false;    // what the hardware model is shown: flips at each look
                                     // that found the line changed
};

}  // namespace fsae::safety::test
