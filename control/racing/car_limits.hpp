#pragma once
// The car as the lap-time bound sees it: a point mass with a friction circle, a powertrain
// (torque, power and top-speed limits), brakes, drag and rolling resistance, and a turning
// circle. A plain struct of control's own, filled from the car's one declaration,
// [vehicle.dynamics] (config/vehicle_dynamics.hpp), by control::trajectory::car_limits: the
// simulated car is built from the same table, so control/ never includes sim/.

namespace fsae::control::racing {

// Same constant as the simulator's force balance (sim/vehicle/vehicle_model.cpp).
inline constexpr double kGravityMps2 = 9.81;

struct CarLimits {
  double mass_kg = 0;
  double friction_coefficient = 0;  // peak tyre-road friction, lateral and longitudinal
  double motor_torque_max_nm = 0;   // per motor
  int motor_count = 2;              // driven motors sharing the torque and power figures
  double motor_gear_ratio = 0;      // motor turns per wheel turn
  double motor_power_max_w = 0;     // per motor
  double wheel_radius_m = 0;
  double top_speed_mps = 0;
  double brake_force_max_n = 0;  // all wheels at full brake
  double drag_area_m2 = 0;       // Cd * frontal area
  double air_density_kgpm3 = 0;
  double rolling_resistance = 0;  // coefficient: force = c * m * g
  double wheelbase_m = 0;
  double steer_lock_rad = 0;  // road-wheel angle at full lock
};

// Throws std::invalid_argument naming the first field that cannot describe a car (a zero mass,
// a negative drag, ...).
void check_car_limits(const CarLimits& car);

// Force at the wheels with the motors fully on: the lesser of the torque and the power limit
// (power over a speed floored at 0.1 m/s, as the simulator does, so it is finite at rest).
[[nodiscard]] double drive_force_n(const CarLimits& car, double speed_mps) noexcept;
// Drag plus rolling resistance at a speed (both oppose motion).
[[nodiscard]] double resistance_force_n(const CarLimits& car, double speed_mps) noexcept;
// Kinematic radius at full lock (wheelbase / tan(lock)): no line may turn tighter.
[[nodiscard]] double turning_radius_m(const CarLimits& car) noexcept;

}  // namespace fsae::control::racing
