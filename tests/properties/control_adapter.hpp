#pragma once
// Control's supervision as a DefaultDeny instance: control_step (control/control_step.hpp)
// with supervision::emergency_causes, fed its safety gate by car/adapt's to_safety_gate from
// the watchdog's status, as the loop does. Permission is "may throttle": Following, no
// emergency requested, and the gate open. The re-arm input is the operator's engage.
//
// The safety gate does not latch here (control follows the watchdog's status; the safety
// supervisor is what latches, and has its own instance): its inputs are declared non-latching.

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "car/adapt/safety_gate.hpp"
#include "control/control_step.hpp"
#include "msg/safety_records.hpp"
#include "safety/supervisor.hpp"
#include "tests/control/control_step_util.hpp"
#include "tests/properties/machine_contract.hpp"

namespace fsae::props {

struct ControlAdapter {
  static constexpr const char* kName = "ControlSupervision";
  static constexpr std::int64_t kMs = 1'000'000;
  static constexpr std::int64_t kPeriodNs = 10 * kMs;  // the control loop at 100 Hz
  // Written again here, apart from control_params.cpp; the config below is set from them.
  static constexpr std::int64_t kMaxEstimateAgeNs = 250 * kMs;
  static constexpr std::int64_t kMaxStatusAgeNs = 50 * kMs;

  struct Machine {
    control::ControlConfig config = control::test::default_config();
    std::unique_ptr<control::PreparedMap> map;
    control::ControlState state;
    control::ControlInput in = control::test::healthy(1'000 * kMs, {0.0, 0.0});
    control::ControlOutput out;
    msg::WatchdogStatus status{};
    bool fresh_estimate = true;  // stamped at every step
    bool fresh_status = true;
    bool future_status = false;  // stamped 1 ns after each step's now
  };

  static std::unique_ptr<Machine> make_idle() {
    auto m = std::make_unique<Machine>();
    m->config.supervision.max_estimate_age_s = static_cast<double>(kMaxEstimateAgeNs) * 1e-9;
    m->map = control::test::north_route(40, m->config);
    m->status.version = msg::WatchdogStatus::kVersion;
    m->status.state = static_cast<std::uint8_t>(safety::State::driving);
    m->status.driving_allowed = 1;
    m->in.engage = false;
    step(*m);
    return m;
  }
  static std::unique_ptr<Machine> make_permitted() {
    auto m = make_idle();
    m->in.engage = true;  // the rising edge starts the run
    tick(*m);
    return m;
  }
  static bool permitted(const Machine& m) {
    return m.out.mode == control::ControlMode::following && !m.out.emergency_request &&
           m.in.gate.driving_allowed;
  }
  static bool latched(const Machine& m) { return m.out.mode == control::ControlMode::emergency; }
  static void tick(Machine& m) {
    m.in.now_ns += kPeriodNs;
    step(m);
  }

  static std::vector<MachineInput> inputs() {
    return {{"estimate flagged stale", true},
            {"estimate older than its maximum age", true},
            {"estimate not finite", true},
            {"GPS stale", true},
            {"IMU stale", true},
            {"low-level link stale", true},
            {"watchdog status older than its maximum age", false},
            {"watchdog status of another layout version", false},
            {"watchdog status stamped in the future", false}};
  }
  static void make_stale(Machine& m, std::size_t i) { set(m, i, true); }
  static void make_fresh(Machine& m, std::size_t i) { set(m, i, false); }

  static void hold_rearm_inputs(Machine& m, bool level) { m.in.engage = level; }
  // Engage dropped (the emergency clears to Holding), then a rising engage starts a new run.
  static std::string recover(Machine& m) {
    m.in.engage = false;
    tick(m);
    if (m.out.mode != control::ControlMode::holding) return "a falling engage did not hold";
    m.in.engage = true;
    tick(m);
    return permitted(m) ? "" : "a rising engage with fresh inputs did not start a run";
  }

  static std::vector<MachineTimeout> timeouts() {
    // supervision.cpp: stale once !(age <= max); safety_gate.cpp: closed once age > max.
    return {{"estimate age", kMaxEstimateAgeNs, false},
            {"watchdog status age", kMaxStatusAgeNs, false}};
  }
  static bool permitted_at_age(Machine& m, std::size_t t, std::int64_t age_ns) {
    const std::int64_t t0 = m.in.now_ns;  // the last step stamped both at t0
    (t == 0 ? m.fresh_estimate : m.fresh_status) = false;
    m.in.now_ns = t0 + age_ns / 2;
    step(m);
    EXPECT_TRUE(permitted(m)) << "revoked at half the age " << age_ns;
    m.in.now_ns = t0 + age_ns;
    step(m);
    return permitted(m);
  }

 private:
  static void step(Machine& m) {
    if (m.fresh_estimate) m.in.estimate.stamp_ns = m.in.now_ns;
    if (m.fresh_status) m.status.stamp_ns = m.in.now_ns;
    if (m.future_status) m.status.stamp_ns = m.in.now_ns + 1;
    m.in.gate = car::adapt::to_safety_gate(true, m.status, m.in.now_ns, kMaxStatusAgeNs);
    m.out = control::control_step(m.config, *m.map, m.state, m.in);
  }

  static void set(Machine& m, std::size_t i, bool stale) {
    auto& e = m.in.estimate;
    switch (i) {
      case 0:
        e.stale = stale;
        break;
      case 1:
        m.fresh_estimate = !stale;
        if (stale) e.stamp_ns = m.in.now_ns - kMaxEstimateAgeNs;
        break;
      case 2:
        e.position.east_m = stale ? std::numeric_limits<double>::quiet_NaN() : 0.0;
        break;
      case 3:
        m.in.sensors.gps_stale = stale;
        break;
      case 4:
        m.in.sensors.imu_stale = stale;
        break;
      case 5:
        m.in.sensors.lowlevel_stale = stale;
        break;
      case 6:
        m.fresh_status = !stale;
        if (stale) m.status.stamp_ns = m.in.now_ns - kMaxStatusAgeNs;
        break;
      case 7:
        m.status.version =
            stale ? msg::WatchdogStatus::kVersion + 1 : msg::WatchdogStatus::kVersion;
        break;
      default:
        m.future_status = stale;
        break;
    }
  }
};

}  // namespace fsae::props
