#include "safety/watchdog/watchdog_params.hpp"

namespace fsae::safety {

const config::Section<WatchdogParams>& watchdog_section() {
  using P = WatchdogParams;
  static const config::Section<P> section{
      "watchdog",
      {
          // Issue 5: 200 Hz, so a heartbeat loss trips before timeout + 2 periods (10 ms).
          config::real("rate_hz", &P::rate_hz, "Hz", 10.0, 2000.0, 200.0, "Supervisor cycle rate"),
          // Above the control loop's 80 (design.md §2: the watchdog outranks control).
          config::integer("fifo_priority", &P::fifo_priority, "", 0, 98, 90,
                          "SCHED_FIFO priority of the watchdog loop (0 = SCHED_OTHER)"),
          config::integer("cpu", &P::cpu, "", -1, 1023, -1,
                          "CPU to pin the watchdog loop to (-1 = no pinning)"),
          config::flag("lock_memory", &P::lock_memory, true, "mlockall before the loop"),
          config::flag("require_rt", &P::require_rt, false,
                       "Refuse to run when an RT set-up step fails (else warn)"),
          config::text("bind_address", &P::bind_address, "0.0.0.0", {},
                       "IPv4 address the heartbeat socket binds to"),
          config::integer("port", &P::port, "", 1, 65535, 47100,
                          "UDP port for base-station heartbeats (the operator has its own)"),
          config::integer("car_id", &P::car_id, "", 1, 2147483647, 1,
                          "This car's id; datagrams for another car are dropped"),
          config::text("key_file", &P::key_file, "/etc/fsae/heartbeat.key", {},
                       "Pre-shared 32-byte heartbeat key (mode 0600)"),
          // The first heartbeat after a gap echoes a status from before the gap, so a bound
          // below the heartbeat timeout would shorten that timeout (scripts/fault-inject's
          // 200 ms gap tripped at 200 ms); equal to it, nothing older than the timeout is
          // believed.
          config::real("link_max_age_s", &P::link_max_age_s, "s", 0.01, 5.0, 0.2,
                       "A heartbeat echoing a status older than this is stale"),
          config::integer("max_datagrams_per_cycle", &P::max_datagrams_per_cycle, "", 1, 1024, 64,
                          "Datagrams read per cycle at most (a flood cannot stall the loop)"),
          config::text("shm_name", &P::shm_name, "/fsae_safety", {},
                       "Shared-memory segment with the control heartbeat and watchdog status"),
          config::text("default_mode", &P::default_mode, "driverless",
                       {"driverless", "human_on_board"},
                       "Mode requested while no base heartbeat says otherwise"),
          config::text("trip_relay_line", &P::trip_relay_line, "trip_relay", {},
                       "[drivers.gpio] line: trip relay (active = closed = drive power)"),
          config::text("brake_line", &P::brake_line, "brake_release", {},
                       "[drivers.gpio] line: brake release (active = released; else applied)"),
          config::text("alarm_line", &P::alarm_line, "alarm", {}, "[drivers.gpio] line: alarm"),
          config::text("alive_line", &P::alive_line, "alive", {},
                       "[drivers.gpio] line toggled every cycle for the hardware watchdog"),
          config::text("arm_line", &P::arm_line, "arm_button", {},
                       "[drivers.gpio] line: arm button (active = pressed)"),
          config::text("throttle_line", &P::throttle_line, "throttle_switch", {},
                       "[drivers.gpio] line: throttle-pedal switch (active = pressed)"),
          config::text("estop_line", &P::estop_line, "dash_estop", {},
                       "[drivers.gpio] line: dash e-stop (active = pressed)"),
          // Both or neither: "" for a car without sense wiring (no read-back check).
          config::text("drive_power_sense_line", &P::drive_power_sense_line, "drive_power_sense",
                       {}, "[drivers.gpio] input: drive power present after the relay ('' = none)"),
          config::text("brake_sense_line", &P::brake_sense_line, "brake_sense", {},
                       "[drivers.gpio] input: brake applied, read back ('' = none)"),
      }};
  return section;
}

}  // namespace fsae::safety
