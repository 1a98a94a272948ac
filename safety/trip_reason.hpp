#pragma once
// Why the supervisor left (or may not leave) a safe state. One enum for every report: the
// shared-memory status, the status datagram to the base station, logs and the test tables.
// A trip has one first reason (what latched Emergency) and a set of active causes (what is
// still wrong now); a reset is accepted only when the set is empty.

#include <cstdint>
#include <string>

namespace fsae::safety {

// Values travel in shared memory and in datagrams: append only, never renumber.
enum class TripReason : std::uint8_t {
  none = 0,
  base_stop = 1,            // explicit STOP datagram from the base station
  base_link_lost = 2,       // no valid base heartbeat within the timeout (driverless mode)
  base_go_dropped = 3,      // GO switched off while Driving (FS: GO off -> emergency)
  control_dead = 4,         // control heartbeat absent or its process gone
  control_stopped = 5,      // control process stopped (SIGSTOP, state 'T')
  control_frozen = 6,       // control process alive but its counter stopped advancing
  control_emergency = 7,    // control asked for it (fence post, stale sensor, low-level fault)
  dash_estop = 8,           // the e-stop button on the dash
  self_check = 9,           // the watchdog's own check failed (output readback, ...)
  arm_enable_dropped = 10,  // base station withdrew arming permission while armed
  hardware_mismatch = 11,   // the relay's or the brake's read-back disagreed past the debounce
};
inline constexpr int kTripReasonCount = 12;

[[nodiscard]] const char* to_string(TripReason reason) noexcept;

// A set of TripReasons as bits (bit n = reason n); none is never a member.
using CauseSet = std::uint32_t;
[[nodiscard]] CauseSet cause_bit(TripReason r) noexcept;
// The members' names joined by separator ("link_lost|control_dead"), or "none" when empty: for
// logs, where a reader should not decode bits.
[[nodiscard]] std::string cause_names(CauseSet causes, char separator = '|');
// The lowest-numbered member, or none. Lower numbers are the more direct human requests.
[[nodiscard]] TripReason first_cause(CauseSet causes) noexcept;

// Why an arming sequence was abandoned (not a trip: the relay goes open, nothing latches).
enum class ArmFault : std::uint8_t {
  none = 0,
  released_early = 1,    // arm button let go before a hold step ended
  throttle_pressed = 2,  // throttle pedal switch closed during arming (PIC "AF 2/3")
  cause_active = 3,      // a trip cause appeared during arming
  not_permitted = 4,     // arm pressed while arming is refused (cause active, no permission)
};

[[nodiscard]] const char* to_string(ArmFault fault) noexcept;

}  // namespace fsae::safety
