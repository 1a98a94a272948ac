#pragma once
// Control's normalised command to the Arduino's raw units (research/original-system.md §2.4):
// steering -128 (full left) .. 127 (full right), throttle and brake 0..255, never both (a brake
// above zero zeroes the throttle). Pure.

#include "control/control_step.hpp"
#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "msg/actuator_command.hpp"

namespace fsae::car::adapt {

// Fills the raw fields (steer, throttle, brake) and the version; the stamps are the cycle's.
void to_raw_command(const control::ActuatorCommand& normalised, msg::ActuatorCommand& out) noexcept;

// The raw command as the low-level encoder takes it.
[[nodiscard]] drivers::lowlevel::ActuatorCommand to_lowlevel(
    const msg::ActuatorCommand& c) noexcept;

}  // namespace fsae::car::adapt
