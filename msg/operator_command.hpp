#pragma once
// Operator -> control commands and control's replies (issue 13 §3), carried by the SpscRings of
// the control segment (msg/control_segment.hpp): fsae-operator, or `fsae-control ctl` until it
// exists, writes commands; the loop answers every one, a refusal with its reason. Fixed size,
// no pointers, so a command can be checked field by field: anything out of range is refused
// with the field named (bad_field), never acted on.

#include <cstdint>
#include <type_traits>

#include "msg/car_mode.hpp"

namespace fsae::msg {

enum class OperatorCommandKind : std::uint8_t {
  none = 0,
  set_mode = 1,        // mode (and laps for autonomous: 0 = the map's own end or one lap)
  load_map = 2,        // the map in the segment's slot map_slot, generation map_generation
  manual_drive = 3,    // steering/throttle/brake, normalised; honoured in manual mode only
  save_recording = 4,  // stop recording and save the map to the run's maps (non-RT, atomic)
};
inline constexpr std::uint8_t kOperatorCommandKindCount = 5;

struct OperatorCommand {
  static constexpr std::uint32_t kVersion = 1;
  std::uint32_t version;
  std::uint32_t seq;             // the sender's, strictly increasing; echoed in the reply
  std::int64_t sent_ns;          // CLOCK_MONOTONIC at the sender; manual drive goes stale from here
  std::uint8_t kind;             // OperatorCommandKind
  std::uint8_t mode;             // CarMode, for set_mode
  std::uint16_t laps;            // autonomous: laps to drive on a closed map (0 = one)
  std::uint32_t map_slot;        // load_map: 0 or 1
  std::uint32_t map_generation;  // load_map: the operator's count, echoed in the vehicle state
  float steering;                // manual: -1 full left .. +1 full right
  float throttle;                // manual: 0..1
  float brake;                   // manual: 0..1
  std::uint32_t reserved;
};
static_assert(std::is_trivially_copyable_v<OperatorCommand>);
static_assert(sizeof(OperatorCommand) == 48, "ring layout: bump kVersion on change");

enum class Refusal : std::uint8_t {
  accepted = 0,
  bad_version,         // the command's version is not ours
  bad_field,           // a field out of range (text names it)
  not_in_this_mode,    // e.g. manual drive outside manual mode, a map swap while driving
  no_map,              // autonomous without a loaded map
  map_invalid,         // the map failed validation; the previous map is kept
  estimate_not_ready,  // autonomous or record with a stale estimate
  watchdog_not_ready,  // the safety supervisor does not permit driving
  busy,                // a map is being prepared; try again
  nothing_recorded,    // save_recording with no recording
};

// "accepted", "bad_version", ...
[[nodiscard]] constexpr const char* to_string(Refusal r) noexcept {
  switch (r) {
    case Refusal::accepted:
      return "accepted";
    case Refusal::bad_version:
      return "bad_version";
    case Refusal::bad_field:
      return "bad_field";
    case Refusal::not_in_this_mode:
      return "not_in_this_mode";
    case Refusal::no_map:
      return "no_map";
    case Refusal::map_invalid:
      return "map_invalid";
    case Refusal::estimate_not_ready:
      return "estimate_not_ready";
    case Refusal::watchdog_not_ready:
      return "watchdog_not_ready";
    case Refusal::busy:
      return "busy";
    case Refusal::nothing_recorded:
      return "nothing_recorded";
  }
  return "?";
}

struct OperatorReply {
  static constexpr std::uint32_t kVersion = 1;
  static constexpr std::size_t kTextBytes = 80;
  std::uint32_t version;
  std::uint32_t seq;      // the command's
  std::int64_t stamp_ns;  // when the loop decided
  std::uint8_t refusal;   // Refusal; accepted = 0
  std::uint8_t mode;      // CarMode after the command
  std::uint16_t reserved;
  std::uint32_t reserved2;
  char text[kTextBytes];  // NUL-terminated: what was wrong, or what was done
};
static_assert(std::is_trivially_copyable_v<OperatorReply>);
static_assert(sizeof(OperatorReply) == 104, "ring layout: bump kVersion on change");

}  // namespace fsae::msg
