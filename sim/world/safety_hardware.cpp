#include "sim/world/safety_hardware.hpp"

#include <cmath>

namespace fsae::sim {

const config::Section<SafetyHardwareParams>& safety_hardware_section() {
  using P = SafetyHardwareParams;
  static const config::Section<P> section{
      "sim.safety",
      {config::real("watchdog_timeout_s", &P::watchdog_timeout_s, "s", 0.005, 5, 0.1,
                    "External watchdog: the alive line must toggle within this")}};
  return section;
}

SafetyHardware::SafetyHardware(const SafetyHardwareParams& params)
    : timeout_ns_(static_cast<std::int64_t>(std::llround(params.watchdog_timeout_s * 1e9))) {}

void SafetyHardware::step(std::int64_t now_ns, const SupervisorLines& lines) {
  if (first_) {
    first_ = false;
    last_alive_ = lines.alive_level;
  } else if (lines.alive_level != last_alive_) {
    last_alive_ = lines.alive_level;
    last_toggle_ns_ = now_ns;
    seen_toggle_ = true;
    if (tripped_ && acknowledged_) {
      tripped_ = false;
      acknowledged_ = false;
    }
  }
  fresh_ = seen_toggle_ && now_ns - last_toggle_ns_ <= timeout_ns_;
  if (seen_toggle_ && !fresh_ && !tripped_) {
    tripped_ = true;
    acknowledged_ = false;
    ++trips_;
  }
  if (tripped_ && !lines.trip_relay_closed) acknowledged_ = true;
  drive_power_ = lines.trip_relay_closed && fresh_ && !tripped_;
  const bool brake = lines.brake_requested || !fresh_ || tripped_;
  if (brake && !brake_) {
    const bool expired = seen_toggle_ && !lines.brake_requested;
    brake_since_ns_ = expired ? last_toggle_ns_ + timeout_ns_ : now_ns;
  }
  brake_ = brake;
  alarm_ = lines.alarm || tripped_;
}

}  // namespace fsae::sim
