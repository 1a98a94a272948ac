#pragma once
// Stanley lateral control (Hoffmann et al. 2007, "Autonomous automobile trajectory tracking for
// off-road driving"): the heading error plus atan(k e / (v_soft + v)) for the front axle's
// cross-track error e, with the paper's two additions for a real car: a yaw-rate damping term
// (the measured yaw rate against the rate the path's curvature asks for at this speed) and the
// curvature's steady-state steer, atan(wheelbase x curvature), fed forward, without which a
// constant curve is held only by a standing cross-track error.

#include "control/controllers/lateral_input.hpp"

namespace fsae::control::controllers {

struct StanleyConfig {
  double gain_per_s;           // k: how fast cross-track error decays (1/s)
  double softening_mps;        // keeps the cross-track term finite at standstill
  double max_steer_angle_rad;  // road-wheel angle at full lock, to normalise to -1..1
  double rate_limit_per_s;     // normalised steering change per second; 0 = none
  double heading_gain;         // weight of the heading error (1 = Hoffmann's)
  double yaw_rate_gain_s;      // road-wheel rad per rad/s of yaw rate beyond the path's; 0 = none
  double wheelbase_m;          // for the curvature feed-forward
  double feedforward_gain;     // weight of atan(wheelbase x curvature); 0 = none
};

struct StanleyState {
  double output = 0.0;
  // The terms of the last step, road-wheel radians, for logging.
  double heading_term_rad = 0.0;
  double cross_track_term_rad = 0.0;
  double yaw_damping_term_rad = 0.0;
  double feedforward_term_rad = 0.0;
};

// Returns normalised steering, -1 left .. +1 right; a non-finite input holds the last output.
// The input's cross-track is the front axle's (lateral_input.hpp for the conventions).
double stanley_step(const StanleyConfig& c, StanleyState& s, const LateralInput& in, double dt_s);

}  // namespace fsae::control::controllers
