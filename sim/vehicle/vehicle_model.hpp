#pragma once
// Planar vehicle: a dynamic bicycle model with linear tyres, blended into the kinematic
// bicycle model at low speed (where slip angles divide by a vanishing speed), with first-order
// actuators for steering (plus a slew limit), brake and motor torque.
//
// Pure: no clock, no I/O, nothing allocated. Time advances only through step() (one fixed
// step of params.step_s) or advance_to(now_ns) (as many fixed steps as fit).
// Frames: world is ENU (x east, y north), yaw_rad counter-clockwise from east; body x forward,
// y left. The car never reverses: the original car has no reverse command.

#include <cstdint>

#include "sim/vehicle/vehicle_params.hpp"

namespace fsae::sim {

// What the low-level controller drives. Fractions are 0..1; values outside are clamped.
struct ActuatorInputs {
  double steer_target_rad = 0;  // road-wheel angle asked of the steering loop, + left
  double throttle_frac = 0;     // share of the available drive force
  double brake_frac = 0;        // share of brake_force_max_n
  bool drive_power = true;      // trip relay closed: false cuts motor torque
};

struct VehicleState {
  double x_m = 0;  // world ENU position of the centre of mass
  double y_m = 0;
  double yaw_rad = 0;
  double vx_mps = 0;  // body frame velocity of the centre of mass
  double vy_mps = 0;
  double yaw_rate_radps = 0;
  double steer_rad = 0;     // actual road-wheel angle
  double drive_frac = 0;    // actual motor torque share, after the lag
  double brake_frac = 0;    // actual brake share, after the lag
  double ax_body_mps2 = 0;  // body-frame acceleration (what an accelerometer senses, less g)
  double ay_body_mps2 = 0;
  double drive_force_n = 0;  // intermediate terms, for the truth log
  double brake_force_n = 0;
  double blend_fraction = 0;  // 0 kinematic .. 1 dynamic
  std::int64_t time_ns = 0;
};

class VehicleModel {
 public:
  explicit VehicleModel(const VehicleParams& params);

  void reset(const VehicleState& state) noexcept { state_ = state; }
  // Puts the car at rest at a pose (teleport); actuators keep their state.
  void place(double x_m, double y_m, double yaw_rad) noexcept;

  void step(const ActuatorInputs& inputs) noexcept;
  // Steps while a whole step fits before now_ns; returns the number of steps taken.
  int advance_to(std::int64_t now_ns, const ActuatorInputs& inputs) noexcept;

  [[nodiscard]] const VehicleState& state() const noexcept { return state_; }
  [[nodiscard]] const VehicleParams& params() const noexcept { return params_; }
  [[nodiscard]] double speed_mps() const noexcept;
  [[nodiscard]] std::int64_t step_ns() const noexcept { return step_ns_; }

  // Available drive force at a speed with the motors fully on (torque, power and speed limits).
  [[nodiscard]] double max_drive_force_n(double speed_mps) const noexcept;

 private:
  VehicleParams params_;
  VehicleState state_;
  std::int64_t step_ns_;
};

}  // namespace fsae::sim
