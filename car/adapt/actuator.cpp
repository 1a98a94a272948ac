#include "car/adapt/actuator.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::car::adapt {
namespace {

// NaN reads as 0 (nothing commanded), never as a clamped extreme.
long scaled(double v, double scale) noexcept {
  return std::isfinite(v) ? std::lround(v * scale) : 0;
}

}  // namespace

void to_raw_command(const control::ActuatorCommand& n, msg::ActuatorCommand& out) noexcept {
  out.version = msg::ActuatorCommand::kVersion;
  // Steering is scaled by 127 both ways, so full left is -127 (-128 is the firmware's limit).
  out.steer_cmd = static_cast<std::int16_t>(std::clamp(scaled(n.steering, 127.0), -128L, 127L));
  const long brake = std::clamp(scaled(n.brake, 255.0), 0L, 255L);
  const long throttle = brake > 0 ? 0 : std::clamp(scaled(n.throttle, 255.0), 0L, 255L);
  out.throttle_cmd = static_cast<std::uint8_t>(throttle);
  out.brake_cmd = static_cast<std::uint8_t>(brake);
}

drivers::lowlevel::ActuatorCommand to_lowlevel(const msg::ActuatorCommand& c) noexcept {
  return {c.steer_cmd, c.throttle_cmd, c.brake_cmd};
}

}  // namespace fsae::car::adapt
