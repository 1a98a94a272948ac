#pragma once
// LQR lateral control on the dynamic bicycle model's error states (Rajamani, "Vehicle Dynamics
// and Control", 2nd ed., §2.5 and §3.2-3.3): the lateral offset of the centre of mass from the
// path e1, its rate, the heading error e2 and its rate, plus the steering actuator's own angle
// (a first-order lag, so the gains know the wheel arrives late). The gains depend on speed: they
// are designed OFF the loop (lqr_design.hpp) for a table of speeds and interpolated here, so the
// step is a handful of multiplications, bounded and allocation-free.
//
// The curvature is fed forward as the steady-state cornering solution: the road-wheel angle
// L k + K_V v^2 k (the understeer gradient K_V) and the heading error the car then holds (its
// sideslip), so on a constant curve the feedback has nothing left to do and e1 settles at zero.
// Same conventions as Stanley (lateral_input.hpp): compass headings, curvature and yaw rate
// positive turning right, cross-track positive left of the path, steering normalised -1 left ..
// +1 right.

#include <array>
#include <cstddef>

#include "control/controllers/lateral_input.hpp"

namespace fsae::control::controllers {

// e1, e1 rate, e2, e2 rate, actual road-wheel angle (the controller's model of the servo).
inline constexpr std::size_t kLqrStates = 5;
// Table capacity: 25 m/s top speed (control.speed's range) in 0.5 m/s steps, with room to spare.
inline constexpr std::size_t kLqrMaxSpeeds = 64;

// Gains at one design speed, in Rajamani's left-positive frame (steer left positive): the
// command is u = u_ss - K (x - x_ss), with the steady state per unit of (left-positive) curvature.
struct LqrGainPoint {
  double speed_mps = 0.0;
  std::array<double, kLqrStates> k{};
  double steer_per_curvature_rad_m = 0.0;    // L + K_V v^2
  double heading_per_curvature_rad_m = 0.0;  // e2 held on the curve: -l_r + l_f m v^2 / (C_r L)
};

struct LqrConfig {
  std::array<LqrGainPoint, kLqrMaxSpeeds> table{};  // speeds ascending, evenly spaced
  std::size_t count = 0;
  double max_steer_angle_rad = 0.0;  // road-wheel angle at full lock, to normalise to -1..1
  double rate_limit_per_s = 0.0;     // normalised steering change per second; 0 = none
  double steer_lag_s = 0.0;          // the servo model's time constant (as designed)
  double max_approach_rad = 0.0;     // heading error a large offset is closed at; 0 = unbounded
  double feedforward_gain = 1.0;     // weight of the curvature's steady state; 0 = none
};

// The shared input, its cross-track the centre of mass's (the model's point), and the
// curvature the feed-forward uses: the path's a preview ahead (the servo lags), + right.
struct LqrInput : LateralInput {
  double feedforward_curvature_1pm = 0.0;
};

struct LqrState {
  double output = 0.0;
  double servo_model_rad = 0.0;  // road-wheel angle the servo model says the wheel has reached
  // The terms of the last step, road-wheel radians (+ right), for logging; they add up to the
  // command before its clamp and rate limit.
  double feedforward_term_rad = 0.0;
  double lateral_term_rad = 0.0;
  double lateral_rate_term_rad = 0.0;
  double heading_term_rad = 0.0;
  double heading_rate_term_rad = 0.0;
  double servo_term_rad = 0.0;
};

// The table's point at a speed: linear between design speeds, the end points beyond them.
// Continuous in speed. Needs count >= 1.
[[nodiscard]] LqrGainPoint lqr_gains_at(const LqrConfig& c, double speed_mps) noexcept;

// Returns normalised steering, -1 left .. +1 right; a non-finite input holds the last output.
double lqr_step(const LqrConfig& c, LqrState& s, const LqrInput& in, double dt_s) noexcept;

}  // namespace fsae::control::controllers
