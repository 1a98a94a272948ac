#include "tests/mission/car_rig.hpp"

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>

#include "rt/clock.hpp"
#include "safety/trip_reason.hpp"
#include "sim/app/ctl_socket.hpp"

namespace fsae::mission {
namespace {

using safety::ArmStep;
using safety::State;
using safety::test::wait_until;
using namespace std::chrono_literals;

void sleep_s(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

std::string read_file(const std::string& path, std::size_t last_bytes) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.size() > last_bytes ? text.substr(text.size() - last_bytes) : text;
}

}  // namespace

const char* to_string(Proc p) {
  switch (p) {
    case Proc::sim:
      return "fsae-sim";
    case Proc::watchdog:
      return "fsae-watchdog";
    case Proc::control:
      return "fsae-control";
    case Proc::basestation:
      return "fsae-basestation";
  }
  return "?";
}

CarRig::CarRig(const Binaries& bins, const RunSettings& settings) : bins_(bins), s_(settings) {
  start(Proc::sim);
  const auto devices = s_.sim_dir / "devices.json";
  if (!wait_until([&] { return std::filesystem::exists(devices); }, 15s)) {
    throw std::runtime_error("fsae-sim wrote no devices.json within 15 s:\n" + log_tail(Proc::sim));
  }
  nlohmann::json dev = nlohmann::json::parse(std::ifstream(devices));
  link_ = std::make_unique<LowLevelLink>(dev.at("lowlevel_tty").get<std::string>(),
                                         (s_.run_dir / "lowlevel-link").string());
  // fsae-control gets the simulator's devices with the cuttable cable in place of the pty.
  dev["lowlevel_tty"] = link_->path();
  control_devices_ = (s_.run_dir / "devices-control.json").string();
  std::ofstream(control_devices_) << dev.dump(2) << "\n";
  brake_ = std::make_unique<BrakeWatch>(s_.gpio_shm);
  if (!wait_until([&] { return tail_.open(dev.at("truth_csv").get<std::string>()); }, 5s)) {
    throw std::runtime_error("no truth.csv from fsae-sim");
  }
  start(Proc::watchdog);
  start_control();
  start(Proc::basestation);
}

CarRig::~CarRig() {
  base_.kill_and_reap();
  control_.kill_and_reap();
  watchdog_.kill_and_reap();
  brake_.reset();
  link_.reset();
  sim_.signal(SIGTERM);
  if (!wait_until([&] { return ::waitpid(sim_.pid, nullptr, WNOHANG) == sim_.pid; }, 3s)) {
    sim_.kill_and_reap();
  }
  sim_.pid = -1;
  safety_.reset();
  ipc::ShmSegment::remove(s_.safety_shm);
  ipc::ShmSegment::remove(s_.control_shm);
  drivers::gpio::SimHardware::remove(s_.gpio_shm);
}

std::string CarRig::log_path(Proc p) const {
  return (s_.run_dir / (std::string(to_string(p)) + ".log")).string();
}

std::string CarRig::log_tail(Proc p) const {
  return read_file(log_path(p), 2000);
}

void CarRig::start(Proc p) {
  switch (p) {
    case Proc::sim:
      sim_ = safety::test::spawn(sim_command(bins_, s_), log_path(p));
      break;
    case Proc::watchdog:
      watchdog_ = safety::test::spawn(watchdog_command(bins_, s_), log_path(p));
      attach_safety();
      break;
    case Proc::control:
      start_control();
      break;
    case Proc::basestation:
      base_ = safety::test::spawn(basestation_command(bins_, s_), log_path(p), true);
      (void)base_.type("Ay");  // arm permission, as the operator gives it before arming
      break;
  }
}

void CarRig::attach_safety() {
  safety_.reset();
  try {
    safety_.emplace(ipc::ShmObject<msg::SafetyShm>::attach(s_.safety_shm, 5s));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("fsae-watchdog: ") + e.what() + "\n" +
                             log_tail(Proc::watchdog));
  }
}

void CarRig::start_control() {
  const std::string log = log_path(Proc::control);
  std::error_code ec;
  const auto before = std::filesystem::exists(log) ? std::filesystem::file_size(log, ec) : 0;
  control_ = safety::test::spawn(control_command(bins_, s_, control_devices_), log);
  // A refusal comes at once (arguments, a missing device); 3 s is a start-up's worth.
  const bool exited =
      wait_until([&] { return ::waitpid(control_.pid, nullptr, WNOHANG) == control_.pid; }, 3s);
  if (!exited) {
    whole_job_ = true;
    return;
  }
  control_.pid = -1;
  whole_job_ = false;
  // What this attempt printed: its first line says why.
  std::string said = read_file(log, 100000);
  const auto size_now = said.size();
  said = before < size_now ? said.substr(static_cast<std::size_t>(before)) : said;
  said = said.substr(0, said.find('\n'));
  if (control_refusal_ != said) {
    std::fprintf(stderr, "mission: fsae-control refused the whole job (%s); running --loop-only\n",
                 said.c_str());
  }
  control_refusal_ = said;
  control_ = safety::test::spawn(control_loop_only_command(bins_, s_), log);
}

std::string CarRig::sim_ctl(const std::vector<std::string>& words) {
  return sim::app::ctl_request_blocking((s_.sim_dir / "ctl.sock").string(), words);
}

CtlResult CarRig::control_ctl(const std::vector<std::string>& words) {
  const std::string out = (s_.run_dir / "control-ctl.out").string();
  std::filesystem::remove(out);
  safety::test::Child c = safety::test::spawn(control_ctl_command(bins_, s_, words), out);
  CtlResult r;
  r.exit_code = c.wait_exit();
  r.output = read_file(out, 4000);
  std::ofstream(log_path(Proc::control) + ".ctl", std::ios::app)
      << "$ ctl " << nlohmann::json(words).dump() << " -> " << r.exit_code << "\n"
      << r.output;
  return r;
}

msg::WatchdogStatus CarRig::status() const {
  msg::WatchdogStatus s{};
  if (safety_) (void)(*safety_)->watchdog.try_load(s);
  return s;
}

std::string CarRig::describe() const {
  const msg::WatchdogStatus s = status();
  char buf[260];
  std::snprintf(buf, sizeof buf,
                "state %s, trip %s, causes 0x%x, control emergency code %u, arm step %s, last arm "
                "fault %s, brake %s",
                to_string(static_cast<State>(s.state)),
                to_string(static_cast<safety::TripReason>(s.trip_reason)), s.causes,
                s.control_emergency_code, to_string(static_cast<ArmStep>(s.arm_step)),
                to_string(static_cast<safety::ArmFault>(s.last_arm_fault)),
                brake_->applied() ? "applied" : "released");
  return buf;
}

CarRig::SimStatus CarRig::sim_status() {
  const nlohmann::json j = nlohmann::json::parse(sim_ctl({"status"}));
  SimStatus s;
  s.time_s = j.at("time_s").get<double>();
  s.speed_mps = j.at("speed_mps").get<double>();
  s.east_m = j.at("east_m").get<double>();
  s.north_m = j.at("north_m").get<double>();
  s.drive_power = j.at("drive_power").get<bool>();
  s.ebrake_latched = j.value("ebrake_latched", false);
  return s;
}

bool CarRig::fail(const std::string& where) {
  why_ = where + " (" + describe() + ")";
  return false;
}

void CarRig::clear_stop() {
  (void)base_.type("Cy");
  sleep_s(0.06);
  (void)base_.type("Ay");
}

bool CarRig::to_ready() {
  (void)sim_ctl({"arm", "up"});
  (void)base_.type("Ny");
  // GO off in Driving trips the car (base_go_dropped); the reset below must come after that,
  // or its edge is spent while still Driving.
  if (state() == State::driving && !wait_until([&] { return state() != State::driving; }, 2s)) {
    return fail("GO off");
  }
  if ((status().causes & safety::cause_bit(safety::TripReason::base_stop)) != 0) clear_stop();
  // fsae-control latches its own emergency (a fence post, a stale sensor); the operator
  // clears it by a mode change, as on the car.
  if (whole_job_ &&
      (status().causes & safety::cause_bit(safety::TripReason::control_emergency)) != 0) {
    (void)control_ctl({"mode", "idle"});
  }
  if (state() != State::off) {
    if (!wait_until([&] { return status().causes == 0; }, 5s)) return fail("causes before reset");
    (void)base_.type("Ry");
    if (!wait_until([&] { return state() == State::off; }, 2s)) return fail("reset");
    sleep_s(0.55);  // the 0.5 s reset pulse ends, so the next reset is a fresh edge
  }
  if (!wait_until([&] { return status().causes == 0 && state() == State::off; }, 5s)) {
    return fail("causes in Off");
  }
  // A restarted watchdog takes the base station's arm permission only once it has adopted
  // the base's session (safety/README.md, the link), a few heartbeats after it starts.
  if (!wait_until(
          [&] {
            const msg::WatchdogStatus st = status();
            return st.last_heartbeat_ns > 0 && st.stamp_ns - st.last_heartbeat_ns < 250'000'000;
          },
          5s)) {
    return fail("no base heartbeat");
  }
  // A press refused by a transient (e.g. the first heartbeats after a watchdog restart) is
  // aborted and needs a fresh press: up to three, as the fault-injection bench retries.
  bool held = false;
  for (int press = 0; press < 3 && !held; ++press) {
    (void)sim_ctl({"arm", "down"});
    held = wait_until(
        [&] { return static_cast<ArmStep>(status().arm_step) == ArmStep::wait_release; }, 2s);
    (void)sim_ctl({"arm", "up"});
    if (!held) sleep_s(0.3);
  }
  if (!held) return fail("arming (3 presses)");
  if (!wait_until([&] { return state() == State::ready; }, 2s)) return fail("ready");
  return true;
}

bool CarRig::to_driving() {
  if (!to_ready()) return false;
  sleep_s(5.05);  // the rule's 5 s in Ready
  (void)base_.type("Gy");
  if (!wait_until([&] { return state() == State::driving && !brake_->applied(); }, 2s)) {
    return fail("driving");
  }
  return true;
}

std::int64_t CarRig::press_stop() {
  const std::int64_t t0 = rt::monotonic_now_ns();
  (void)base_.type("s");
  return t0;
}

void CarRig::kill(Proc p) {
  switch (p) {
    case Proc::sim:
      sim_.kill_and_reap();
      break;
    case Proc::watchdog:
      watchdog_.kill_and_reap();
      break;
    case Proc::control:
      control_.kill_and_reap();
      break;
    case Proc::basestation:
      base_.kill_and_reap();
      break;
  }
}

void CarRig::restart(Proc p) {
  kill(p);
  if (p == Proc::watchdog) {
    ipc::ShmSegment::remove(s_.safety_shm);
    start(Proc::watchdog);
    // The whole job finds the new segment by itself (issue 13 item 5); the loop-only job
    // keeps writing to the old one, so it is restarted with the watchdog.
    if (!whole_job_) {
      control_.kill_and_reap();
      start_control();
    }
    return;
  }
  start(p);
}

void CarRig::poll_truth() {
  tail_.poll(truth_);
}

bool CarRig::stop_control_for_report() {
  control_.signal(SIGTERM);
  const bool exited =
      wait_until([&] { return ::waitpid(control_.pid, nullptr, WNOHANG) == control_.pid; }, 5s);
  if (exited) control_.pid = -1;
  return exited;
}

}  // namespace fsae::mission
