#pragma once
// safety::Supervisor as a DefaultDeny instance, on the supervisor tests' scripted rig
// (tests/safety/supervisor_rig.hpp: healthy inputs every tick, timings written again there).
// Permission is the outputs' driving_allowed bit; the re-arm inputs are the base's reset
// and GO levels.

#include <memory>
#include <string>
#include <vector>

#include "tests/properties/machine_contract.hpp"
#include "tests/safety/supervisor_rig.hpp"

namespace fsae::props {

struct SupervisorAdapter {
  using Rig = safety::test::Rig;
  static constexpr const char* kName = "SafetySupervisor";
  static constexpr std::int64_t kPeriodNs = 5 * safety::test::kMs;  // the watchdog's cycle

  static std::unique_ptr<Rig> make_idle() { return std::make_unique<Rig>(); }
  static std::unique_ptr<Rig> make_permitted() {
    auto r = make_idle();
    r->arm_to_ready();
    r->ready_to_driving();
    return r;
  }
  static bool permitted(const Rig& r) { return r.out.driving_allowed; }
  static bool latched(const Rig& r) { return r.state() == safety::State::emergency; }
  static void tick(Rig& r) { r.tick(kPeriodNs); }

  static std::vector<MachineInput> inputs() {
    return {{"base heartbeat older than the timeout", true},
            {"no base heartbeat seen", true},
            {"base STOP", true},
            {"arm enable withdrawn", true},
            {"GO released", true},
            {"control heartbeat absent", true},
            {"control process dead", true},
            {"control process stopped", true},
            {"control counter frozen", true},
            {"control requests an emergency", true},
            {"dash e-stop", true},
            {"self-check failed", true},
            {"read-back: drive power lost", true}};
  }

  static void make_stale(Rig& r, std::size_t i) { set(r, i, true); }
  static void make_fresh(Rig& r, std::size_t i) { set(r, i, false); }

  static void hold_rearm_inputs(Rig& r, bool level) {
    r.in.base.reset = level;
    r.in.base.go = level;
  }

  // Reset (a rising edge with no cause left) to Off, a fresh press of arm through the whole
  // sequence, the ready delay, then a rising edge of GO; GO held high through it all must not
  // drive.
  static std::string recover(Rig& r) {
    using safety::State;
    r.in.base.reset = false;
    r.in.base.go = true;  // held from before: not an edge
    r.tick(kPeriodNs);
    r.in.base.reset = true;
    r.tick(kPeriodNs);
    r.in.base.reset = false;
    if (r.state() != State::off) return "a rising reset with no cause left did not go to Off";
    r.arm_to_ready();
    if (r.state() != State::ready) return "a fresh arming did not reach Ready";
    r.run(safety::test::kReadyDelay);
    r.tick(kPeriodNs);
    if (permitted(r)) return "GO held high through the arming drove without an edge";
    r.in.base.go = false;
    r.tick(kPeriodNs);
    r.in.base.go = true;
    r.tick(kPeriodNs);
    return permitted(r) ? "" : "a rising GO after the ready delay did not drive";
  }

  static std::vector<MachineTimeout> timeouts() {
    // safety/supervisor.cpp: the link is fresh while age < timeout; control is frozen once
    // the counter has not moved for more than its timeout; a read-back disagreement counts
    // once it has lasted the debounce.
    return {{"base heartbeat timeout", safety::test::kBaseTimeout, true},
            {"control counter timeout", safety::test::kControlTimeout, false},
            {"read-back debounce", safety::test::kReadbackDebounce, true},
            // design.md §5: GO counts only after the ready delay with the pedal released.
            {"ready delay before GO", safety::test::kReadyDelay, false, true}};
  }

  // The input was last fresh at the last step (t0); steps at t0 + age / 2 and t0 + age.
  static bool permitted_at_age(Rig& r, std::size_t t, std::int64_t age_ns) {
    if (t == 3) return go_after(r, age_ns);
    std::int64_t t0 = r.in.now_ns;
    switch (t) {
      case 0:
        r.auto_heartbeat = false;
        r.in.base.last_heartbeat_ns = t0;
        break;
      case 1:
        r.auto_counter = false;  // it advanced at the last step
        break;
      default:
        // The disagreement starts at the next step, which is t0.
        r.in.readback = {true, false, false};
        r.in.now_ns += kPeriodNs;
        t0 = r.in.now_ns;
        r.step();
        break;
    }
    r.in.now_ns = t0 + age_ns / 2;
    r.step();
    EXPECT_TRUE(permitted(r)) << "revoked at half the age " << age_ns;
    r.in.now_ns = t0 + age_ns;
    r.step();
    return permitted(r);
  }

 private:
  // A new arming (the permitted rig is left behind): GO's rising edge comes `age_ns` after
  // Ready was entered with the pedal released.
  static bool go_after(Rig& r, std::int64_t age_ns) {
    r = Rig{};
    r.arm_to_ready();
    EXPECT_EQ(r.state(), safety::State::ready);
    const std::int64_t t0 = r.s().ready_clear_since_ns;
    r.in.now_ns = t0 + age_ns;
    r.in.base.go = true;
    r.step();
    return permitted(r);
  }

  static void set(Rig& r, std::size_t i, bool stale) {
    using safety::ControlProcess;
    auto& in = r.in;
    switch (i) {
      case 0:
        r.auto_heartbeat = !stale;
        if (stale) in.base.last_heartbeat_ns = in.now_ns - safety::test::kBaseTimeout;
        break;
      case 1:
        r.auto_heartbeat = !stale;
        in.base.heartbeat_seen = !stale;
        break;
      case 2:
        in.base.stop = stale;
        break;
      case 3:
        in.base.arm_enable = !stale;
        break;
      case 4:
        in.base.go = !stale;
        break;
      case 5:
        in.control.present = !stale;
        break;
      case 6:
        in.control.process = stale ? ControlProcess::dead : ControlProcess::running;
        break;
      case 7:
        in.control.process = stale ? ControlProcess::stopped : ControlProcess::running;
        break;
      case 8:
        r.auto_counter = !stale;
        // Up to the timeout the frozen counter is still within it: the next step is past.
        if (stale) r.run(safety::test::kControlTimeout, kPeriodNs);
        break;
      case 9:
        in.control.emergency_code = stale ? 7U : 0U;
        break;
      case 10:
        in.panel.dash_estop = stale;
        break;
      case 11:
        in.self_check_ok = !stale;
        break;
      default:
        r.ideal_hardware = !stale;
        if (stale) {
          in.readback = {true, false, false};  // wired, no drive power, brake released
          r.run(safety::test::kReadbackDebounce, kPeriodNs);  // lasted 75 ms at its end
        }
        break;
    }
  }
};

}  // namespace fsae::props
