#pragma once
// [vehicle.dynamics]: the car's figures (mass, inertia, tyres, motors, brakes, steering
// actuator, drag), declared once. The simulator's vehicle model (sim/vehicle), the grip speed
// rule's car (control/trajectory/grip_speed), the LQR's design model
// (control/controllers/lqr_design) and the lap-time bound (sim/tools, fsae-laptime) all read
// this one table, so one edit changes the car for every part, as [vehicle]
// (config/vehicle_geometry.hpp) does for where things are on it.
//
// The figures are per motor for two driven rear motors: the simulator's force balance
// (sim/vehicle/vehicle_model.cpp) doubles them, so the count is not a parameter.

#include "config/params.hpp"

namespace fsae::config {

struct VehicleDynamics {
  double mass_kg;                        // car plus driver
  double yaw_inertia_kgm2;               // about the vertical axis through the centre of mass
  double cornering_stiffness_front_npr;  // both front tyres together, N per rad of slip
  double cornering_stiffness_rear_npr;   // both rear tyres together
  double friction_coefficient;           // peak tyre-road friction, lateral and longitudinal
  double wheel_radius_m;
  double motor_torque_max_nm;   // per motor
  double motor_gear_ratio;      // motor turns per wheel turn
  double motor_power_max_w;     // per motor
  double top_speed_mps;         // drive force fades to zero here (motor speed limit)
  double motor_lag_s;           // first-order lag from throttle command to torque
  double brake_force_max_n;     // all four wheels at full brake
  double brake_lag_s;           // hydraulic lag from brake command to force
  double steer_lock_rad;        // road-wheel angle at full lock, either side
  double steer_rate_max_radps;  // steering actuator slew limit at the road wheels
  double steer_lag_s;           // steering actuator's first-order time constant
  double drag_area_m2;          // Cd * frontal area
  double air_density_kgpm3;
  double rolling_resistance;  // coefficient, force = c * m * g
};

// Driven motors the per-motor figures describe (see above).
inline constexpr int kDrivenMotors = 2;

const Section<VehicleDynamics>& vehicle_dynamics_section();

// The declared defaults, computed once: what a part's copy starts from before the composition
// sets it from the configured [vehicle.dynamics].
[[nodiscard]] const VehicleDynamics& default_vehicle_dynamics();

}  // namespace fsae::config
