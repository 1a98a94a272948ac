#include "sim/vehicle/vehicle_params.hpp"

namespace fsae::sim {

const config::Section<VehicleParams>& vehicle_section() {
  using P = VehicleParams;
  using config::real;
  // Figures: the paper (seed/) says "in excess of 250 kg" and 80 km/h; the wheel radius is the
  // original firmware's 0.2575 m (research/original-system.md §2.4). The rest are typical
  // small-FSAE values (estimates, not measurements of REV) chosen so the declared top speed,
  // ~0.5 g of drive and ~1 g of braking come out of the force balance.
  static const config::Section<P> section{
      "sim.vehicle",
      {
          real("mass_kg", &P::mass_kg, "kg", 100, 1000, 325,
               "Car (about 250 kg) plus a 75 kg driver"),
          real("yaw_inertia_kgm2", &P::yaw_inertia_kgm2, "kg m^2", 10, 2000, 160,
               "Yaw moment of inertia"),
          real("cornering_stiffness_front_npr", &P::cornering_stiffness_front_npr, "N/rad", 1000,
               200000, 22000, "Front axle cornering stiffness (linear tyre)"),
          real("cornering_stiffness_rear_npr", &P::cornering_stiffness_rear_npr, "N/rad", 1000,
               200000, 26000, "Rear axle cornering stiffness (linear tyre)"),
          real("friction_coefficient", &P::friction_coefficient, "", 0.1, 3.0, 1.3,
               "Tyre-road friction that caps each axle's lateral force"),
          real("wheel_radius_m", &P::wheel_radius_m, "m", 0.1, 0.5, 0.2575,
               "Loaded wheel radius (original firmware's odometry constant)"),
          real("motor_torque_max_nm", &P::motor_torque_max_nm, "N m", 1, 500, 40,
               "Peak torque of each of the two rear motors"),
          real("motor_gear_ratio", &P::motor_gear_ratio, "", 1, 20, 4.5,
               "Reduction from motor to wheel"),
          real("motor_power_max_w", &P::motor_power_max_w, "W", 100, 100000, 8000,
               "Peak power of each motor"),
          real("top_speed_mps", &P::top_speed_mps, "m/s", 1, 60, 22.5,
               "Speed at which the motors reach their speed limit (80 km/h = 22.2 m/s)"),
          real("motor_lag_s", &P::motor_lag_s, "s", 0.001, 1, 0.03,
               "Motor controller's torque response time constant"),
          real("brake_force_max_n", &P::brake_force_max_n, "N", 100, 20000, 3200,
               "Braking force at full brake (about 1 g)"),
          real("brake_lag_s", &P::brake_lag_s, "s", 0.001, 2, 0.15,
               "Hydraulic brake time constant (servo and line)"),
          real("steer_lock_rad", &P::steer_lock_rad, "rad", 0.05, 1.0, 0.42,
               "Road-wheel angle at full lock (about 24 deg)"),
          real("steer_rate_max_radps", &P::steer_rate_max_radps, "rad/s", 0.05, 20, 0.9,
               "Steering motor slew limit at the road wheels"),
          real("steer_lag_s", &P::steer_lag_s, "s", 0.001, 2, 0.08,
               "Steering position loop time constant"),
          real("drag_area_m2", &P::drag_area_m2, "m^2", 0, 5, 1.1,
               "Drag coefficient times frontal area"),
          real("air_density_kgpm3", &P::air_density_kgpm3, "kg/m^3", 0.5, 1.5, 1.2, "Air density"),
          real("rolling_resistance", &P::rolling_resistance, "", 0, 0.2, 0.015,
               "Rolling resistance coefficient"),
          real("kinematic_below_mps", &P::kinematic_below_mps, "m/s", 0.1, 10, 2.0,
               "Below this speed the kinematic model alone is used (slip angles are ill-defined)"),
          real("dynamic_above_mps", &P::dynamic_above_mps, "m/s", 0.2, 20, 4.0,
               "Above this speed the dynamic model alone is used"),
          real("step_s", &P::step_s, "s", 1e-4, 0.01, 0.001, "Fixed integration step"),
      }};
  return section;
}

}  // namespace fsae::sim
