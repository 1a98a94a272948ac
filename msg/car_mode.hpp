#pragma once
// What fsae-control is doing, as the operator sets it (issue 13 §3). Modes change only on
// operator commands; the safety supervisor's state is separate (msg/safety_records.hpp).

#include <cstdint>

namespace fsae::msg {

enum class CarMode : std::uint8_t {
  idle = 0,        // brake held, nothing driven
  record = 1,      // a person drives; the recorder builds a map with its landmarks
  autonomous = 2,  // drive the loaded map (laps on a closed map), stop at its end
  manual = 3,      // drive commands from the operator link, rate-limited, stale -> brake
  stopped = 4,     // braked to a standstill after a run or a refusal; idle on request
};
inline constexpr std::uint8_t kCarModeCount = 5;

// "idle", "record", ...; "?" for a value no mode has.
[[nodiscard]] constexpr const char* to_string(CarMode m) noexcept {
  switch (m) {
    case CarMode::idle:
      return "idle";
    case CarMode::record:
      return "record";
    case CarMode::autonomous:
      return "autonomous";
    case CarMode::manual:
      return "manual";
    case CarMode::stopped:
      return "stopped";
  }
  return "?";
}

}  // namespace fsae::msg
