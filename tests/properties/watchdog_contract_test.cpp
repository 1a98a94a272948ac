// The default-deny contract (machine_contract.hpp) for the watchdog's control probe: how
// fsae-watchdog judges the control process, from the heartbeat control writes into the safety
// segment (its version, counter, pid and emergency code) and the process probe's look at that
// pid (safety/watchdog/process_probe.hpp), through the real Watchdog::cycle
// (tests/safety/watchdog_rig.hpp: loopback UDP, the simulated GPIO bank, the real segment,
// scripted time). Permission is what control reads back: the published WatchdogStatus in
// Driving with driving_allowed. A stopped or vanished control process is a real child
// process here, stopped with SIGSTOP or reaped.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <memory>
#include <string>
#include <vector>

#include "tests/properties/machine_contract.hpp"
#include "tests/safety/watchdog_rig.hpp"

namespace fsae::props {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// A child that waits to be killed; stopped on request. Killed and reaped when destroyed.
class Child {
 public:
  Child() : pid_(::fork()) {
    if (pid_ == 0) {
      for (;;) ::pause();
    }
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  [[nodiscard]] pid_t pid() const { return pid_; }
  // Returns once the kernel reports it stopped, so the probe's next look sees 'T'.
  void stop() {
    ::kill(pid_, SIGSTOP);
    int status = 0;
    ::waitpid(pid_, &status, WUNTRACED);
  }
  // Kills and reaps it: its pid then names no process.
  void end() {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -pid_;  // remembered, negated: not killed again
  }
  [[nodiscard]] pid_t last_pid() const { return pid_ < 0 ? -pid_ : pid_; }

 private:
  pid_t pid_;
};

struct WatchdogProbeAdapter {
  static constexpr const char* kName = "WatchdogControlProbe";
  static constexpr std::int64_t kPeriodNs = 5 * kMs;  // the rig's watchdog cycle
  // Written again here and given to the supervisor the watchdog runs (not the default 30 ms).
  static constexpr std::int64_t kControlTimeoutNs = 40 * kMs;

  struct Machine {
    safety::test::WatchdogRig rig{config()};
    // What control writes: its layout version, a pid, the counter and its emergency code.
    bool writing = true;
    std::uint32_t version = msg::ControlHeartbeat::kVersion;
    pid_t pid = ::getpid();
    std::uint32_t emergency_code = 0;
    std::unique_ptr<Child> child;
    Machine() { rig.control_alive = false; }  // this adapter writes the heartbeat itself
  };
  static safety::SupervisorConfig config() {
    auto c = safety::test::fast_config();
    c.control_timeout_ns = kControlTimeoutNs;
    return c;
  }

  static std::unique_ptr<Machine> make_idle() {
    auto m = std::make_unique<Machine>();
    tick(*m);
    return m;
  }
  static std::unique_ptr<Machine> make_permitted() {
    auto m = make_idle();
    drive(*m);
    return m;
  }
  static bool permitted(const Machine& m) {
    msg::WatchdogStatus st{};
    if (!m.rig.shm->watchdog.try_load(st)) return false;
    return st.state == static_cast<std::uint8_t>(safety::State::driving) && st.driving_allowed != 0;
  }
  static bool latched(const Machine& m) { return m.rig.state() == safety::State::emergency; }
  static void tick(Machine& m) { cycle(m, kPeriodNs); }

  static std::vector<MachineInput> inputs() {
    return {{"control heartbeat stops", true},
            {"control heartbeat of another layout version", true},
            {"control process gone", true},
            {"control process stopped", true},
            {"control requests an emergency", true}};
  }
  static void make_stale(Machine& m, std::size_t i) {
    switch (i) {
      case 0:
        m.writing = false;
        // Within the timeout the watchdog still trusts the last counter.
        for (std::int64_t t = kPeriodNs; t <= kControlTimeoutNs; t += kPeriodNs) tick(m);
        break;
      case 1:
        m.version = msg::ControlHeartbeat::kVersion + 1;
        break;
      case 2:
        m.child = std::make_unique<Child>();
        m.child->end();
        m.pid = m.child->last_pid();
        break;
      case 3:
        m.child = std::make_unique<Child>();
        m.child->stop();
        m.pid = m.child->pid();
        break;
      default:
        m.emergency_code = 3;
        break;
    }
  }
  static void make_fresh(Machine& m, std::size_t) {
    m.writing = true;
    m.version = msg::ControlHeartbeat::kVersion;
    m.pid = ::getpid();
    m.emergency_code = 0;
    m.child.reset();
  }

  // The base station's reset and GO levels.
  static void hold_rearm_inputs(Machine& m, bool level) {
    m.rig.base_flags = safety::flags::arm_enable |
                       (level ? safety::flags::reset | safety::flags::go : std::uint16_t{0});
  }
  // A rising reset with no cause left, then a fresh arming on the panel and a rising GO.
  static std::string recover(Machine& m) {
    m.rig.base_flags = safety::flags::arm_enable;
    tick(m);
    m.rig.base_flags = safety::flags::arm_enable | safety::flags::reset;
    tick(m);
    if (m.rig.state() != safety::State::off) return "a rising reset did not go to Off";
    m.rig.base_flags = safety::flags::arm_enable;
    drive(m);
    return permitted(m) ? "" : "a fresh arming and a rising GO did not drive";
  }

  static std::vector<MachineTimeout> timeouts() {
    // safety/supervisor.cpp: frozen once the counter has not moved for more than the timeout.
    return {{"control counter timeout", kControlTimeoutNs, false}};
  }
  // The last cycle (t0) saw a new counter; control then stops writing.
  static bool permitted_at_age(Machine& m, std::size_t, std::int64_t age_ns) {
    m.writing = false;
    cycle(m, age_ns / 2);
    EXPECT_TRUE(permitted(m)) << "revoked at half the age " << age_ns;
    cycle(m, age_ns - age_ns / 2);
    return permitted(m);
  }

 private:
  static void cycle(Machine& m, std::int64_t dt_ns) {
    if (m.writing) {
      msg::ControlHeartbeat hb{};
      hb.version = m.version;
      hb.pid = m.pid;
      hb.counter = ++m.rig.counter;
      hb.stamp_ns = m.rig.now + dt_ns;
      hb.emergency_code = m.emergency_code;
      m.rig.shm->control.store(hb);
    }
    m.rig.cycle(dt_ns);
  }
  // The rig's walk into Driving, with this adapter's heartbeat in every cycle.
  static void drive(Machine& m) {
    auto& r = m.rig;
    using safety::test::Lines;
    for (int i = 0; i < 5; ++i) tick(m);
    r.press(Lines::arm, true);
    for (int i = 0; i < 50 && r.wd->supervisor().state().arm_step != safety::ArmStep::wait_release;
         ++i) {
      tick(m);
    }
    r.press(Lines::arm, false);
    for (int i = 0; i < 50 && r.state() != safety::State::ready; ++i) tick(m);
    for (int i = 0; i < 1001; ++i) tick(m);  // the 5 s ready delay
    r.base_flags = safety::flags::arm_enable | safety::flags::go;
    tick(m);
  }
};

using WatchdogMachines = testing::Types<WatchdogProbeAdapter>;
INSTANTIATE_TYPED_TEST_SUITE_P(Watchdog, DefaultDeny, WatchdogMachines, MachineNames);

}  // namespace
}  // namespace fsae::props
