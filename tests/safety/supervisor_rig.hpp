#pragma once
// A scripted timeline for the supervisor: healthy inputs by default (fresh base heartbeat
// every tick, control counter advancing), so each test changes only what it is about.
// The timings are written here again, independently of safety_params.cpp (style.md §11), and
// all differ, so a test that confuses two of them fails.

#include <cstdint>

#include "safety/supervisor.hpp"

namespace fsae::safety::test {

inline constexpr std::int64_t kMs = 1'000'000;
inline constexpr std::int64_t kDebounce = 20 * kMs;
inline constexpr std::int64_t kHold = 400 * kMs;
inline constexpr std::int64_t kRelaySettle = 50 * kMs;
inline constexpr std::int64_t kConfirm = 300 * kMs;
inline constexpr std::int64_t kSettle = 700 * kMs;
inline constexpr std::int64_t kReleaseSettle = 150 * kMs;
inline constexpr std::int64_t kReadyDelay = 5000 * kMs;
inline constexpr std::int64_t kBaseTimeout = 200 * kMs;
inline constexpr std::int64_t kControlTimeout = 30 * kMs;
inline constexpr std::int64_t kAlarm = 1500 * kMs;
inline constexpr std::int64_t kReadbackDebounce = 80 * kMs;

inline SupervisorConfig rig_config() {
  return SupervisorConfig{kDebounce,       kHold,          kRelaySettle,     kConfirm,
                          kSettle,         kReleaseSettle, kReadyDelay,      kBaseTimeout,
                          kControlTimeout, kAlarm,         kReadbackDebounce};
}

struct Rig {
  Supervisor sup{rig_config()};
  SupervisorInputs in;
  SupervisorOutputs out;
  bool auto_heartbeat = true;   // base heartbeat arrives at every tick
  bool auto_counter = true;     // control counter advances at every tick
  bool ideal_hardware = false;  // read-back wired and equal to the last step's command

  Rig() {
    in.now_ns = 1'000 * kMs;
    in.base.arm_enable = true;
    in.control.present = true;
    in.control.process = ControlProcess::running;
    step();
  }
  const SupervisorState& s() const { return sup.state(); }
  State state() const { return sup.state().state; }

  SupervisorOutputs step() {
    if (auto_heartbeat) {
      in.base.heartbeat_seen = true;
      in.base.last_heartbeat_ns = in.now_ns;
    }
    if (auto_counter) ++in.control.counter;
    if (ideal_hardware) {
      in.readback.wired = true;
      in.readback.drive_power = sup.state().commanded_relay_closed;
      in.readback.brake_applied = sup.state().commanded_brake_applied;
    }
    out = sup.step(in);
    return out;
  }
  // Advances the clock by dt and steps once.
  SupervisorOutputs tick(std::int64_t dt) {
    in.now_ns += dt;
    return step();
  }
  // Steps every `period` until `total` has passed (the last step lands exactly on it).
  void run(std::int64_t total, std::int64_t period = 5 * kMs) {
    std::int64_t done = 0;
    while (done + period <= total) {
      tick(period);
      done += period;
    }
    if (done < total) tick(total - done);
  }

  // Presses arm and walks the whole sequence into Ready.
  void arm_to_ready() {
    in.panel.arm_button = false;
    tick(kMs);
    in.panel.arm_button = true;
    tick(kMs);  // Off -> Arming (debounce)
    run(kDebounce);
    run(kHold);
    run(kRelaySettle);
    run(kConfirm);
    run(kSettle);
    in.panel.arm_button = false;
    tick(kMs);  // wait_release -> release_settle
    run(kReleaseSettle);
  }
  void ready_to_driving() {
    run(kReadyDelay);
    in.base.go = true;
    tick(kMs);
  }
};

}  // namespace fsae::safety::test
