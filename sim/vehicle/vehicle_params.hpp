#pragma once
// [sim.vehicle]: the REV car's figures for the simulated vehicle, declared once in
// vehicle_params.cpp (where each default's source is given).

#include "config/params.hpp"
#include "config/vehicle_geometry.hpp"

namespace fsae::sim {

struct VehicleParams {
  double mass_kg;           // car plus driver
  double yaw_inertia_kgm2;  // about the vertical axis through the centre of mass
  // From [vehicle] (config/vehicle_geometry.hpp), declared once there for the car and the
  // simulator alike; whoever builds a VehicleModel from a configured [vehicle] sets them.
  double wheelbase_m = config::default_vehicle_geometry().wheelbase_m;
  double cg_to_front_m = config::default_vehicle_geometry().cg_to_front_m;
  double cornering_stiffness_front_npr;  // both front tyres together, N per rad of slip
  double cornering_stiffness_rear_npr;   // both rear tyres together
  double friction_coefficient;           // caps each axle's lateral force at mu * its load
  double wheel_radius_m;
  double motor_torque_max_nm;   // per motor; two rear motors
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
  double rolling_resistance;   // coefficient, force = c * m * g
  double kinematic_below_mps;  // pure kinematic model at or below this speed
  double dynamic_above_mps;    // pure dynamic model at or above; linear blend between
  double step_s;               // fixed integration step
};

const config::Section<VehicleParams>& vehicle_section();

}  // namespace fsae::sim
