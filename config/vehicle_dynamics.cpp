#include "config/vehicle_dynamics.hpp"

namespace fsae::config {

const Section<VehicleDynamics>& vehicle_dynamics_section() {
  using D = VehicleDynamics;
  // Figures: the paper (seed/) says "in excess of 250 kg" and 80 km/h; the wheel radius is the
  // original firmware's 0.2575 m (research/original-system.md §2.4). The rest are typical
  // small-FSAE values (estimates, not measurements of REV) chosen so the declared top speed,
  // ~0.5 g of drive and ~1 g of braking come out of the force balance: measure the car.
  static const Section<D> section{
      "vehicle.dynamics",
      {
          real("mass_kg", &D::mass_kg, "kg", 100, 1000, 325,
               "Car (about 250 kg) plus a 75 kg driver"),
          real("yaw_inertia_kgm2", &D::yaw_inertia_kgm2, "kg m^2", 10, 2000, 160,
               "Yaw moment of inertia"),
          real("cornering_stiffness_front_npr", &D::cornering_stiffness_front_npr, "N/rad", 1000,
               200000, 22000, "Front axle cornering stiffness, both tyres (linear tyre)"),
          real("cornering_stiffness_rear_npr", &D::cornering_stiffness_rear_npr, "N/rad", 1000,
               200000, 26000, "Rear axle cornering stiffness, both tyres (linear tyre)"),
          real("friction_coefficient", &D::friction_coefficient, "", 0.1, 3.0, 1.3,
               "Peak tyre-road friction (the simulator caps each axle's lateral force at mu * its "
               "load)"),
          real("wheel_radius_m", &D::wheel_radius_m, "m", 0.1, 0.5, 0.2575,
               "Loaded wheel radius (original firmware's odometry constant)"),
          real("motor_torque_max_nm", &D::motor_torque_max_nm, "N m", 1, 500, 40,
               "Peak torque of each of the two rear motors"),
          real("motor_gear_ratio", &D::motor_gear_ratio, "", 1, 20, 4.5,
               "Reduction from motor to wheel"),
          real("motor_power_max_w", &D::motor_power_max_w, "W", 100, 100000, 8000,
               "Peak power of each motor"),
          real("top_speed_mps", &D::top_speed_mps, "m/s", 1, 60, 22.5,
               "Speed at which the motors reach their speed limit (80 km/h = 22.2 m/s)"),
          real("motor_lag_s", &D::motor_lag_s, "s", 0.001, 1, 0.03,
               "Motor controller's torque response time constant"),
          real("brake_force_max_n", &D::brake_force_max_n, "N", 100, 20000, 3200,
               "Braking force at full brake (about 1 g)"),
          real("brake_lag_s", &D::brake_lag_s, "s", 0.001, 2, 0.15,
               "Hydraulic brake time constant (servo and line)"),
          real("steer_lock_rad", &D::steer_lock_rad, "rad", 0.05, 1.0, 0.42,
               "Road-wheel angle at full lock (about 24 deg)"),
          real("steer_rate_max_radps", &D::steer_rate_max_radps, "rad/s", 0.05, 20, 0.9,
               "Steering motor slew limit at the road wheels"),
          real("steer_lag_s", &D::steer_lag_s, "s", 0.001, 2, 0.08,
               "Steering position loop time constant"),
          real("drag_area_m2", &D::drag_area_m2, "m^2", 0, 5, 1.1,
               "Drag coefficient times frontal area"),
          real("air_density_kgpm3", &D::air_density_kgpm3, "kg/m^3", 0.5, 1.5, 1.2, "Air density"),
          real("rolling_resistance", &D::rolling_resistance, "", 0, 0.2, 0.015,
               "Rolling resistance coefficient"),
      }};
  return section;
}

const VehicleDynamics& default_vehicle_dynamics() {
  static const VehicleDynamics d = vehicle_dynamics_section().defaults();
  return d;
}

}  // namespace fsae::config
