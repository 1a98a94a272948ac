#include "safety/safety_params.hpp"

#include <cmath>

namespace fsae::safety {

const config::Section<SafetyParams>& safety_section() {
  using P = SafetyParams;
  // Arming steps follow the original PIC's ticks (research/original-system.md §2.5: 20 ms
  // debounce, 200 ticks hold, 200 ms relay settle, 200 ticks confirm, 500 ticks settle, about
  // 2 s after release; one tick = 19.968 ms, rounded here to whole seconds).
  static const config::Section<P> section{
      "safety",
      {
          config::real("arm_debounce_s", &P::arm_debounce_s, "s", 0.0, 1.0, 0.02,
                       "Arm button must read pressed this long before arming starts"),
          config::real("arm_hold_s", &P::arm_hold_s, "s", 0.0, 60.0, 4.0,
                       "Arming step 1: hold the arm button, relay still open"),
          config::real("relay_settle_s", &P::relay_settle_s, "s", 0.0, 5.0, 0.2,
                       "Arming step 2: relay closed, button still held"),
          config::real("arm_confirm_s", &P::arm_confirm_s, "s", 0.0, 60.0, 4.0,
                       "Arming step 3: keep holding with the throttle pedal released"),
          config::real("arm_settle_s", &P::arm_settle_s, "s", 0.0, 120.0, 10.0,
                       "Arming step 4: throttle pedal released (button may be let go)"),
          config::real("release_settle_s", &P::release_settle_s, "s", 0.0, 60.0, 2.0,
                       "Arming step 6: after the button is released, no throttle, then Ready"),
          // FS rules T14.8.4: at least 5 s in AS Ready before GO; the floor is the rule.
          config::real("ready_delay_s", &P::ready_delay_s, "s", 5.0, 600.0, 5.0,
                       "Time in Ready, throttle pedal released, before GO is accepted"),
          // Issue 5 set 250 ms; issue 13's target (a car whose base station dies at the lap's
          // 8.3 m/s stands still within its braking distance + 2 m) leaves 240 ms, which 250
          // ms alone overran (6.75-6.96 m against 6.75-6.77 m). 200 ms is 1.7 m at 8.3 m/s;
          // at 20 Hz two lost heartbeats in a row pass, three trip.
          config::real("base_timeout_s", &P::base_timeout_s, "s", 0.02, 10.0, 0.2,
                       "Base-station heartbeat timeout (driverless mode)"),
          // The control loop runs at 100 Hz by default: 3 periods, well inside the 50 ms target.
          config::real("control_timeout_s", &P::control_timeout_s, "s", 0.005, 1.0, 0.03,
                       "Control heartbeat counter must advance within this"),
          // ADS-DV emergency: siren 15 s (research/safety-supervisors.md §5.3).
          config::real("emergency_alarm_s", &P::emergency_alarm_s, "s", 0.5, 600.0, 15.0,
                       "Alarm sounds this long after entering Emergency"),
          // Relays and brake valves switch in ~10-20 ms (automotive relay datasheets' operate
          // time) and fsae-sim's sense lines follow within its 1 ms loop: 100 ms (20 watchdog
          // periods) covers both and a briefly starved simulator, and still names a power cut
          // under a Driving car within 0.1 s. The floor keeps a relay's switching from tripping.
          config::real("readback_debounce_s", &P::readback_debounce_s, "s", 0.02, 1.0, 0.1,
                       "Relay/brake read-back may disagree with the command this long"),
      }};
  return section;
}

namespace {
std::int64_t to_ns(double s) noexcept {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}
}  // namespace

SupervisorConfig to_supervisor_config(const SafetyParams& p) noexcept {
  return SupervisorConfig{
      to_ns(p.arm_debounce_s),    to_ns(p.arm_hold_s),         to_ns(p.relay_settle_s),
      to_ns(p.arm_confirm_s),     to_ns(p.arm_settle_s),       to_ns(p.release_settle_s),
      to_ns(p.ready_delay_s),     to_ns(p.base_timeout_s),     to_ns(p.control_timeout_s),
      to_ns(p.emergency_alarm_s), to_ns(p.readback_debounce_s)};
}

}  // namespace fsae::safety
