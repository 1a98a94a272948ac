#pragma once
// The car's safety hardware around our supervisor, as the simulated GPIO bank's "hardware
// side" sees it (drivers/gpio/gpio_sim.hpp): the trip relay that feeds drive power, the
// spring-applied brake that only a live supervisor holds released, the alarm, and an external
// hardware watchdog on the supervisor's alive line. Pure: logical line values in, physical
// effects out, time passed in.
//
// Watchdog: drive power needs the alive line to have toggled within timeout_s (default-deny:
// no toggle yet means no power). A gap longer than the timeout trips it; the trip latches
// until the supervisor opens the trip relay (acknowledges) and the alive line toggles again,
// so a supervisor that stalls and recovers cannot silently re-energise the car.
//
// Brake (as the original PIC and an EBS hold it, issue 13 item 5): applied unless the
// supervisor actively releases it AND the external watchdog is fresh and not tripped. A dead
// process, a released line or a cut wire leave the brake_release line inactive, so they all
// brake; a supervisor that stops toggling brakes the car within the timeout although its
// release line still reads active.

#include <cstdint>

#include "config/params.hpp"

namespace fsae::sim {

struct SafetyHardwareParams {
  double watchdog_timeout_s;
};
const config::Section<SafetyHardwareParams>& safety_hardware_section();

// What our supervisor drives (logical, as the hardware reads it). The defaults are what an
// absent supervisor leaves: relay open, brake not released.
struct SupervisorLines {
  bool trip_relay_closed = false;  // "trip_relay" active: close the relay
  // "brake_release" NOT active (unrequested, released, cut, or driven inactive): keep the
  // brake applied. The hardware brakes anyway while its watchdog is stale or tripped.
  bool brake_requested = true;
  bool alarm = false;
  bool alive_level = false;  // "alive" toggle
};

class SafetyHardware {
 public:
  explicit SafetyHardware(const SafetyHardwareParams& params);
  void step(std::int64_t now_ns, const SupervisorLines& lines);

  [[nodiscard]] bool drive_power() const { return drive_power_; }
  [[nodiscard]] bool brake_applied() const { return brake_; }
  // When the brake was last applied: for an expired watchdog the instant its timeout ran out
  // (a real timer acts then, however late this model is stepped), else the step that saw the
  // release line drop. Meaningful while brake_applied().
  [[nodiscard]] std::int64_t brake_applied_since_ns() const { return brake_since_ns_; }
  [[nodiscard]] bool alarm() const { return alarm_; }
  // Toggled within the timeout (false before the first toggle).
  [[nodiscard]] bool watchdog_fresh() const { return fresh_; }
  [[nodiscard]] bool watchdog_tripped() const { return tripped_; }
  [[nodiscard]] std::uint64_t watchdog_trips() const { return trips_; }

 private:
  std::int64_t timeout_ns_;
  bool seen_toggle_ = false;
  bool last_alive_ = false;
  std::int64_t last_toggle_ns_ = 0;
  bool fresh_ = false;
  bool tripped_ = false;
  bool acknowledged_ = false;
  bool drive_power_ = false;
  bool brake_ = true;
  std::int64_t brake_since_ns_ = 0;
  bool alarm_ = false;
  std::uint64_t trips_ = 0;
  bool first_ = true;
};

}  // namespace fsae::sim
