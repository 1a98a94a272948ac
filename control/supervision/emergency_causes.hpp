#pragma once
// What control asks of the safety side, and when it stops on its own. Default-deny: throttle
// only while the safety state says Driving, and any fence post too close or stale input while
// a run is engaged is an emergency request. Stopping at the end of the map ends in a brake held
// until the next run; no timer releases it (the original released it after 2 s,
// research/original-system.md §8.2 item 10).

#include <cstdint>

#include "control/map/map_types.hpp"

namespace fsae::control::supervision {

// The safety state as control needs it. Filled by the loop from the watchdog's published state
// (safety/ defines the real one); until that is wired, whoever runs the step decides.
struct SafetyGate {
  bool driving_allowed = false;  // true only in the safety state Driving
};

// Why control asks for an emergency: bits, so several causes show at once.
enum EmergencyReason : std::uint32_t {
  emergency_none = 0,
  emergency_fence_post = 1u << 0,
  emergency_estimate_stale = 1u << 1,
  emergency_sensor_stale = 1u << 2,
  emergency_invalid_input = 1u << 3,
};

struct SupervisionConfig {
  // research/original-system.md §5.4: the original stopped within MAPPOINT_RADIUS = 2.75 m.
  double fence_distance_m;
  // An estimate older than this (from its stamp to `now`) counts as stale even if not flagged.
  double max_estimate_age_s;
};

struct SensorHealth {
  bool gps_stale = true;
  bool imu_stale = true;
  bool lowlevel_stale = true;
};

struct FenceCheck {
  bool too_close = false;
  double nearest_m = 0.0;  // to the nearest fence post; +inf with none
  std::uint32_t nearest_index = 0;
};

[[nodiscard]] FenceCheck check_fences(const map::Map& m, const SupervisionConfig& c,
                                      const map::EnuPoint& car);

// The emergency causes present now (not latched; the control step latches them).
[[nodiscard]] std::uint32_t emergency_causes(const SupervisionConfig& c, const FenceCheck& fence,
                                             bool estimate_stale, double estimate_age_s,
                                             const SensorHealth& sensors);

}  // namespace fsae::control::supervision
