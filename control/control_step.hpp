#pragma once
// One closed-loop control step: estimate in, actuator command and supervision requests out.
// Pure (time passed in), allocation-free, no system calls; it runs inside the RT loop.
//
// Modes: Idle (brake held, waiting for a run) -> Following (on a rising edge of `engage` with a
// map and a fresh estimate) -> Stopping (end of an open map, or `engage` dropped; throttle off,
// brake to a stop) -> Holding (stopped; hold brake until the next rising edge of `engage`).
// Emergency (fence post, stale estimate or sensor while Following or Stopping; stale input while
// Holding) latches, requests the emergency and brakes fully, until `engage` drops (then
// Holding). In Idle nothing is requested: stale input only refuses a start (causes_now).

#include <cstdint>

#include "control/control_params.hpp"
#include "control/controllers/longitudinal_ff.hpp"
#include "control/controllers/lqr_lateral.hpp"
#include "control/controllers/pid.hpp"
#include "control/controllers/stanley.hpp"
#include "control/map/map_types.hpp"
#include "control/supervision/emergency_causes.hpp"
#include "control/trajectory/progress.hpp"
#include "control/trajectory/reference.hpp"
#include "control/trajectory/speed_profile.hpp"
#include "control/trajectory/spline.hpp"

namespace fsae::control {

// A map as the loop uses it: the map and its speed profile, computed off the loop. A map with a
// racing line is driven on it: `map`'s waypoints are then the line's points (speed limits from
// the nearest waypoint), and next_waypoint counts along the line.
struct PreparedMap {
  map::Map map;
  trajectory::SpeedProfile profile;
};
static_assert(std::is_trivially_copyable_v<PreparedMap>);

// The curvature rule's profile (trajectory::build_speed_profile).
void prepare_map(const map::Map& m, const trajectory::SpeedConfig& c, PreparedMap& out);
// The configured rule's (c.grip.rule: curvature, or the grip limit on c.car); the grip rule
// refuses a map its profile cannot be computed on, naming why (out is then unusable).
[[nodiscard]] map::Status prepare_map(const map::Map& m, const ControlConfig& c, PreparedMap& out);

// Pose and speed in the map's ENU frame (estimation/ gives its own frame; the loop converts).
struct Estimate {
  std::int64_t stamp_ns = 0;  // when the estimate holds (CLOCK_MONOTONIC)
  map::EnuPoint position{};
  double heading_rad = 0.0;  // compass
  double speed_mps = 0.0;
  bool stale = true;  // the estimator's own verdict
  // Compass: clockwise (turning right) positive. Last, so the fields before it keep their places.
  double yaw_rate_radps = 0.0;
  // The estimator's horizontal position 1-sigma (0: exact); the grip rule slows as it grows.
  double position_sigma_m = 0.0;
};

struct ControlInput {
  std::int64_t now_ns = 0;
  Estimate estimate;
  supervision::SensorHealth sensors;
  supervision::SafetyGate gate;
  bool engage = false;  // the operator's run request, held while the run should go on
};

enum class ControlMode : std::uint8_t { idle, following, stopping, holding, emergency };

// Normalised: steering -1 full left .. +1 full right; throttle and brake 0..1, never both > 0.
struct ActuatorCommand {
  double steering = 0.0;
  double throttle = 0.0;
  double brake = 0.0;
};

struct ControlOutput {
  ActuatorCommand command;
  ControlMode mode = ControlMode::idle;
  bool emergency_request = false;
  std::uint32_t emergency_reasons = 0;  // supervision::EmergencyReason bits, latched
  // Present now, latched or not: why a rising `engage` would be refused.
  std::uint32_t causes_now = 0;
  bool finished = false;  // end of map reached in this run
  // For logging and displays.
  std::size_t next_waypoint = 0;
  std::uint32_t laps = 0;
  double desired_speed_mps = 0.0;
  double bearing_rad = 0.0;
  double cross_track_m = 0.0;
  double nearest_fence_m = 0.0;
};

struct ControlState {
  ControlMode mode = ControlMode::idle;
  std::uint32_t latched_reasons = 0;
  bool engage_was = false;
  bool has_time = false;
  std::int64_t last_now_ns = 0;
  trajectory::ProgressState progress;
  trajectory::PseudoTimeSpline spline;
  controllers::HeadingPidState heading_pid;
  controllers::StanleyState stanley;
  controllers::BrakePidState brake_pid;
  controllers::ThrottlePidState throttle_pid;
  double steering = 0.0;
  controllers::LqrState lqr;
  // The last step's longitudinal feed-forward and the acceleration it planned, for logging.
  double planned_accel_mps2 = 0.0;
  controllers::LongitudinalFf longitudinal_ff;
};

[[nodiscard]] ControlOutput control_step(const ControlConfig& c, const PreparedMap& m,
                                         ControlState& s, const ControlInput& in);

// The operator has seen the emergency (set idle or stopped): it clears as the falling edge of
// engage would, back to holding. An emergency raised while the car already stood disengaged
// (holding, a sensor gone stale) has no falling edge to come and would stay latched for ever.
// A cause that persists latches it again at the next step.
void acknowledge_emergency(ControlState& s) noexcept;

}  // namespace fsae::control
