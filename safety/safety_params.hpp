#pragma once
// The [safety] parameters of the supervisor: every timing of the arming sequence, the ready
// delay and the supervision timeouts. Declared once (config/); seconds in the file, converted
// once to integer nanoseconds for the logic.

#include <cstdint>

#include "config/params.hpp"

namespace fsae::safety {

struct SafetyParams {
  double arm_debounce_s;
  double arm_hold_s;
  double relay_settle_s;
  double arm_confirm_s;
  double arm_settle_s;
  double release_settle_s;
  double ready_delay_s;
  double base_timeout_s;
  double control_timeout_s;
  double emergency_alarm_s;
  double readback_debounce_s;
};

const config::Section<SafetyParams>& safety_section();

// What the logic runs on: the same values in CLOCK_MONOTONIC nanoseconds.
struct SupervisorConfig {
  std::int64_t arm_debounce_ns;
  std::int64_t arm_hold_ns;
  std::int64_t relay_settle_ns;
  std::int64_t arm_confirm_ns;
  std::int64_t arm_settle_ns;
  std::int64_t release_settle_ns;
  std::int64_t ready_delay_ns;
  std::int64_t base_timeout_ns;
  std::int64_t control_timeout_ns;
  std::int64_t emergency_alarm_ns;
  std::int64_t readback_debounce_ns;
};

// Rounds each value to the nearest nanosecond.
[[nodiscard]] SupervisorConfig to_supervisor_config(const SafetyParams& params) noexcept;

}  // namespace fsae::safety
