#pragma once
// A small kinematic bicycle for closed-loop tests of control/ alone (the full vehicle model is
// in sim/). Steering follows the command through a rate limit, speed through first-order drive
// and brake forces.

#include <algorithm>
#include <cmath>

#include "control/map/map_types.hpp"

namespace fsae::control::test {

struct KinematicCar {
  double east_m = 0.0;
  double north_m = 0.0;
  double heading_rad = 0.0;  // compass
  double speed_mps = 0.0;
  double steer_rad = 0.0;
  // sim/vehicle defaults: 1.6 m wheelbase, 0.42 rad lock, 0.9 rad/s steering rate.
  double wheelbase_m = 1.6;
  double lock_rad = 0.42;
  double steer_rate_radps = 0.9;
  double max_accel_mps2 = 3.0;
  double max_brake_mps2 = 8.0;
  double drag_per_s = 0.02;

  [[nodiscard]] map::EnuPoint position() const { return {east_m, north_m}; }

  // steering -1..1 (positive right), throttle and brake 0..1.
  void step(double steering, double throttle, double brake, double dt_s) {
    const double target = std::clamp(steering, -1.0, 1.0) * lock_rad;
    const double ds = steer_rate_radps * dt_s;
    steer_rad += std::clamp(target - steer_rad, -ds, ds);
    double accel = throttle * max_accel_mps2 - drag_per_s * speed_mps;
    accel -= brake * max_brake_mps2;
    speed_mps = std::max(0.0, speed_mps + accel * dt_s);
    // Clockwise yaw for a right (positive) steer.
    heading_rad += speed_mps / wheelbase_m * std::tan(steer_rad) * dt_s;
    east_m += speed_mps * std::sin(heading_rad) * dt_s;
    north_m += speed_mps * std::cos(heading_rad) * dt_s;
  }
};

}  // namespace fsae::control::test
