#pragma once
// The car's safety hardware around our supervisor, as the simulated GPIO bank's "hardware
// side" sees it (drivers/gpio/gpio_sim.hpp): the trip relay that feeds drive power, the brake
// interlock that applies the brake, the alarm, and an external hardware watchdog on the
// supervisor's alive line. Pure: logical line values in, physical effects out, time passed in.
//
// Watchdog: drive power needs the alive line to have toggled within timeout_s (default-deny:
// no toggle yet means no power). A gap longer than the timeout trips it; the trip latches
// until the supervisor opens the trip relay (acknowledges) and the alive line toggles again,
// so a supervisor that stalls and recovers cannot silently re-energise the car.

#include <cstdint>

#include "config/params.hpp"

namespace fsae::sim {

struct SafetyHardwareParams {
  double watchdog_timeout_s;
};
const config::Section<SafetyHardwareParams>& safety_hardware_section();

// What our supervisor drives (logical, as requested).
struct SupervisorLines {
  bool trip_relay_closed = false;  // "trip_relay" active: close the relay
  bool brake_interlock = false;    // "brake_interlock" active: apply the brake
  bool alarm = false;
  bool alive_level = false;  // "alive" toggle
};

class SafetyHardware {
 public:
  explicit SafetyHardware(const SafetyHardwareParams& params);
  void step(std::int64_t now_ns, const SupervisorLines& lines);

  [[nodiscard]] bool drive_power() const { return drive_power_; }
  [[nodiscard]] bool brake_applied() const { return brake_; }
  [[nodiscard]] bool alarm() const { return alarm_; }
  [[nodiscard]] bool watchdog_tripped() const { return tripped_; }
  [[nodiscard]] std::uint64_t watchdog_trips() const { return trips_; }

 private:
  std::int64_t timeout_ns_;
  bool seen_toggle_ = false;
  bool last_alive_ = false;
  std::int64_t last_toggle_ns_ = 0;
  bool tripped_ = false;
  bool acknowledged_ = false;
  bool drive_power_ = false;
  bool brake_ = false;
  bool alarm_ = false;
  std::uint64_t trips_ = 0;
  bool first_ = true;
};

}  // namespace fsae::sim
