#include "control/racing/car_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fsae::control::racing {
namespace {

void require_positive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0)) {
    throw std::invalid_argument(std::string("car: ") + name + " = " + std::to_string(value) +
                                " must be a positive finite number");
  }
}
void require_non_negative(double value, const char* name) {
  if (!(std::isfinite(value) && value >= 0)) {
    throw std::invalid_argument(std::string("car: ") + name + " = " + std::to_string(value) +
                                " must be a finite number >= 0");
  }
}

}  // namespace

void check_car_limits(const CarLimits& c) {
  require_positive(c.mass_kg, "mass_kg");
  require_positive(c.friction_coefficient, "friction_coefficient");
  require_positive(c.motor_torque_max_nm, "motor_torque_max_nm");
  if (c.motor_count < 1) throw std::invalid_argument("car: motor_count must be at least 1");
  require_positive(c.motor_gear_ratio, "motor_gear_ratio");
  require_positive(c.motor_power_max_w, "motor_power_max_w");
  require_positive(c.wheel_radius_m, "wheel_radius_m");
  require_positive(c.top_speed_mps, "top_speed_mps");
  require_positive(c.brake_force_max_n, "brake_force_max_n");
  require_non_negative(c.drag_area_m2, "drag_area_m2");
  require_non_negative(c.air_density_kgpm3, "air_density_kgpm3");
  require_non_negative(c.rolling_resistance, "rolling_resistance");
  require_positive(c.wheelbase_m, "wheelbase_m");
  require_positive(c.steer_lock_rad, "steer_lock_rad");
  if (c.steer_lock_rad >= M_PI / 2) {
    throw std::invalid_argument("car: steer_lock_rad must be below pi/2");
  }
}

double drive_force_n(const CarLimits& c, double speed_mps) noexcept {
  const double motors = static_cast<double>(c.motor_count);
  const double torque_force =
      motors * c.motor_torque_max_nm * c.motor_gear_ratio / c.wheel_radius_m;
  const double power_force = motors * c.motor_power_max_w / std::max(speed_mps, 0.1);
  return std::min(torque_force, power_force);
}

double resistance_force_n(const CarLimits& c, double speed_mps) noexcept {
  return 0.5 * c.air_density_kgpm3 * c.drag_area_m2 * speed_mps * speed_mps +
         c.rolling_resistance * c.mass_kg * kGravityMps2;
}

double turning_radius_m(const CarLimits& c) noexcept {
  return c.wheelbase_m / std::tan(c.steer_lock_rad);
}

}  // namespace fsae::control::racing
