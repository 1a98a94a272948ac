#include "tests/safety/fault_inject/bench.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "safety/link/key_file.hpp"
#include "tests/safety/fast_arming.hpp"

namespace fsae::safety::test {
namespace {

drivers::gpio::GpioParams bank(const std::string& name, const char* lines) {
  auto g = drivers::gpio::gpio_section().defaults();
  g.shm_name = name;
  if (lines != nullptr) g.lines = lines;
  return g;
}

sim::SafetyHardwareParams hardware_params() {
  return sim::safety_hardware_section().defaults();  // the 100 ms external watchdog
}

}  // namespace

Bench::Bench(const BenchPaths& paths, std::uint64_t seed)
    : paths_(paths),
      dir_(std::filesystem::temp_directory_path() /
           ("fsae_fault_inject_" + std::to_string(::getpid()))),
      key_((dir_ / "heartbeat.key").string()),
      log_((dir_ / "processes.log").string()),
      car_gpio_(unique_name("fi_car")),
      base_gpio_name_(unique_name("fi_base")),
      shm_name_(unique_name("fi_safety")),
      watchdog_port_(free_udp_port()),
      car_params_(bank(car_gpio_, nullptr)),
      base_params_(bank(base_gpio_name_, "stop_button=in:0:active_low")),
      car_(drivers::gpio::create_sim_hardware(car_params_)),
      base_gpio_(drivers::gpio::create_sim_hardware(base_params_)),
      hw_(hardware_params()) {
  std::filesystem::create_directories(dir_);
  generate_key_file(key_);
  press(Lines::estop, false);
  press(Lines::arm, false);
  press(Lines::throttle, false);
  press_stop_button(false);
  UdpPeer wd;
  wd.addr = make_address("127.0.0.1", watchdog_port_);
  wd.valid = true;
  proxy_ = std::make_unique<UdpProxy>(wd, seed, load_key_file(key_), 7U);
  start_watchdog();
  // The base station runs on its own PC; on this shared machine SCHED_FIFO 10 (when we may)
  // stands for that, so a compile next door does not starve its heartbeats.
  std::vector<std::string> cmd;
  if (::geteuid() == 0 && ::access("/usr/bin/chrt", X_OK) == 0) cmd = {"/usr/bin/chrt", "-f", "10"};
  for (const std::string& a :
       {paths_.basestation_bin, std::string("--no-ui"), std::string("--set"),
        "basestation.key_file=" + key_, std::string("--set"),
        std::string("basestation.car_address=127.0.0.1"), std::string("--set"),
        "basestation.car_port=" + std::to_string(proxy_->front_port()), std::string("--set"),
        std::string("basestation.car_id=7"), std::string("--set"),
        std::string("basestation.bind_address=127.0.0.1"), std::string("--set"),
        std::string("basestation.stop_line=stop_button"), std::string("--set"),
        "drivers.gpio.shm_name=" + base_gpio_name_, std::string("--set"),
        std::string("drivers.gpio.lines=stop_button=in:0:active_low")}) {
    cmd.push_back(a);
  }
  base_ = spawn(cmd, log_, true);
  (void)type("Ay");
}

Bench::~Bench() {
  base_.kill_and_reap();
  control_.kill_and_reap();
  watchdog_.kill_and_reap();
  proxy_.reset();
  shm_.reset();
  ipc::ShmSegment::remove(shm_name_);
  drivers::gpio::SimHardware::remove(car_gpio_);
  drivers::gpio::SimHardware::remove(base_gpio_name_);
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

void Bench::start_watchdog() {
  std::vector<std::string> cmd = {paths_.watchdog_bin,
                                  "--set",
                                  "watchdog.key_file=" + key_,
                                  "--set",
                                  "watchdog.port=" + std::to_string(watchdog_port_),
                                  "--set",
                                  "watchdog.bind_address=127.0.0.1",
                                  "--set",
                                  "watchdog.car_id=7",
                                  "--set",
                                  "watchdog.shm_name=" + shm_name_,
                                  "--set",
                                  "drivers.gpio.shm_name=" + car_gpio_};
  const std::vector<std::string> fast = fast_arming_args();
  cmd.insert(cmd.end(), fast.begin(), fast.end());
  watchdog_ = spawn(cmd, log_);
  shm_.reset();
  shm_.emplace(ipc::ShmObject<msg::SafetyShm>::attach(shm_name_, std::chrono::seconds(5)));
  control_.kill_and_reap();
  spawn_control();
}

void Bench::restart_watchdog() {
  watchdog_.kill_and_reap();
  ipc::ShmSegment::remove(shm_name_);
  start_watchdog();
  // Until the new watchdog publishes, status() reads zeros ("off, no cause"), and an arm press
  // before its first cycle counts as held from power-up; the base must also re-sync with its
  // new session before it permits arming. Wait for both (a set-up retry otherwise).
  (void)wait(
      [&] {
        const msg::WatchdogStatus s = status();
        return s.version == msg::WatchdogStatus::kVersion && s.cycles > 0 &&
               s.last_heartbeat_ns != 0 && (s.causes & cause_bit(TripReason::base_link_lost)) == 0;
      },
      3.0);
}

void Bench::restart_control() {
  control_.kill_and_reap();
  spawn_control();
}

void Bench::use_control(ControlWriter writer) {
  if (writer == ControlWriter::fsae_control && paths_.control_bin.empty()) {
    throw std::runtime_error("no fsae-control given (--control)");
  }
  writer_ = writer;
  restart_control();
}

void Bench::spawn_control() {
  control_ = test::spawn_control(
      writer_, writer_ == ControlWriter::standin ? paths_.standin_bin : paths_.control_bin,
      shm_name_, log_);
}

void Bench::pump() {
  // A hardware watchdog is retriggered by every edge of the alive line, however seldom this
  // process looks. Sampling the level would miss the toggles while this SCHED_OTHER process
  // is starved for longer than the 100 ms timeout, and the simulated hardware would cut drive
  // power although the watchdog kept toggling: so any change since the last look is an edge.
  const std::uint64_t changes = car_.state(Lines::alive).changes;
  if (changes != alive_changes_) {
    alive_changes_ = changes;
    alive_edge_level_ = !alive_edge_level_;
  }
  sim::SupervisorLines l;
  l.trip_relay_closed = car_.active(Lines::relay);
  l.brake_requested = !car_.active(Lines::brake_release);
  l.alarm = car_.active(Lines::alarm);
  l.alive_level = alive_edge_level_;
  hw_.step(rt::monotonic_now_ns(), l);
  // The read-back the watchdog checks: what the hardware did.
  (void)car_.drive(Lines::power_sense, hw_.drive_power());
  (void)car_.drive(Lines::brake_sense, hw_.brake_applied());
}

msg::WatchdogStatus Bench::status() const {
  msg::WatchdogStatus s{};
  (void)(*shm_)->watchdog.try_load(s);
  return s;
}

bool Bench::set_go(bool on) {
  go_ = on;
  return type(on ? "Gy" : "Ny");
}

void Bench::clear_stop() {
  // The base may be in STOP (button, earlier row): clear it and give arm permission again.
  (void)type("Cy");
  sleep(0.06);
  (void)type("Ay");
  go_ = false;
}

std::string Bench::describe() const {
  const msg::WatchdogStatus s = status();
  char buf[200];
  std::snprintf(
      buf, sizeof buf,
      "state %s, trip %s, causes 0x%x, arm step %s, arm fault %s, drive power %s, "
      "hardware watchdog trips %llu",
      to_string(static_cast<State>(s.state)), to_string(static_cast<TripReason>(s.trip_reason)),
      s.causes, to_string(static_cast<ArmStep>(s.arm_step)),
      to_string(static_cast<ArmFault>(s.last_arm_fault)), hw_.drive_power() ? "on" : "off",
      static_cast<unsigned long long>(hw_.watchdog_trips()));
  return buf;
}

bool Bench::to_ready() {
  const auto fail = [&](const char* where) {
    setup_error_ = std::string(where) + " (" + describe() + ")";
    std::fprintf(stderr, "to_ready: %s\n", setup_error_.c_str());
    return false;
  };
  proxy_->set_fault(Fault::none);
  press(Lines::arm, false);
  press(Lines::throttle, false);
  press(Lines::estop, false);
  press_stop_button(false);
  if (state() == State::ready && drive_power()) return true;
  // Ready with the simulated hardware watchdog tripped: the relay must open to clear it.
  if (state() == State::ready && !leave_ready()) return fail("leaving Ready without power");
  sleep(0.02);
  if ((status().causes & cause_bit(TripReason::base_stop)) != 0) clear_stop();
  if (state() != State::off) {
    if (!wait([&] { return status().causes == 0; }, 2.0)) return fail("causes before reset");
    (void)type("Ry");
    if (!wait([&] { return state() == State::off; }, 2.0)) return fail("reset");
    sleep(0.55);  // let the 0.5 s reset pulse end, so the next reset is a fresh edge
  }
  if (!wait([&] { return status().causes == 0 && state() == State::off; }, 3.0)) {
    return fail("causes in Off");
  }
  // A press refused or aborted by a transient cause fails the set-up; the row retries it and
  // counts the retry (fault_inject_main.cpp, set_up()).
  sleep(0.03);
  press(Lines::arm, true);
  const bool armed =
      wait([&] { return static_cast<ArmStep>(status().arm_step) == ArmStep::wait_release; }, 2.0);
  press(Lines::arm, false);
  if (!armed) return fail("arming");
  press(Lines::arm, false);
  if (!wait([&] { return state() == State::ready && drive_power(); }, 2.0)) return fail("ready");
  return true;
}

bool Bench::settle_in_ready(double s) {
  sleep(s);
  if (state() == State::ready) return true;
  setup_error_ = "left Ready before the fault (" + describe() + ")";
  std::fprintf(stderr, "settle_in_ready: %s\n", setup_error_.c_str());
  return false;
}

bool Bench::leave_ready() {
  press(Lines::estop, true);
  const bool ok = wait([&] { return state() == State::emergency; }, 1.0);
  press(Lines::estop, false);
  return ok;
}

bool Bench::to_driving() {
  if (!set_go(false) || !to_ready()) return false;
  sleep(5.05);  // the rule's 5 s in Ready
  const bool ok = set_go(true) && wait([&] { return state() == State::driving && !brake(); }, 2.0);
  if (!ok) {
    setup_error_ = "driving (" + describe() + ")";
    std::fprintf(stderr, "to_driving: %s\n", setup_error_.c_str());
  }
  return ok;
}

std::string Bench::log_tail() const {
  std::string s;
  if (FILE* f = std::fopen(log_.c_str(), "r")) {
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
  }
  return s.size() > 3000 ? s.substr(s.size() - 3000) : s;
}

}  // namespace fsae::safety::test
