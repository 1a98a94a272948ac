#include "sim/vehicle/vehicle_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsae::sim {
namespace {

constexpr double kGravity = 9.81;
// Below this speed the car is treated as stopped: resistances cannot push it backwards.
constexpr double kStopSpeed = 1e-3;
// Drive force fades to zero over the last 5 % below top speed, like a motor speed limiter.
constexpr double kTopSpeedFadeShare = 0.05;

double clamp01(double v) {
  return std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0);
}

}  // namespace

VehicleModel::VehicleModel(const VehicleParams& params)
    : params_(params), step_ns_(static_cast<std::int64_t>(std::llround(params.step_s * 1e9))) {
  if (params_.cg_to_front_m >= params_.wheelbase_m) {
    throw std::invalid_argument("vehicle.cg_to_front_m must be less than vehicle.wheelbase_m");
  }
  if (params_.dynamic_above_mps <= params_.kinematic_below_mps) {
    throw std::invalid_argument(
        "sim.vehicle.dynamic_above_mps must be greater than kinematic_below_mps");
  }
}

void VehicleModel::place(double x_m, double y_m, double yaw_rad) noexcept {
  state_.x_m = x_m;
  state_.y_m = y_m;
  state_.yaw_rad = yaw_rad;
  state_.vx_mps = state_.vy_mps = state_.yaw_rate_radps = 0;
  state_.ax_body_mps2 = state_.ay_body_mps2 = 0;
}

double VehicleModel::speed_mps() const noexcept {
  return std::hypot(state_.vx_mps, state_.vy_mps);
}

double VehicleModel::max_drive_force_n(double speed_mps) const noexcept {
  const auto& p = params_;
  const double torque_force = 2.0 * p.motor_torque_max_nm * p.motor_gear_ratio / p.wheel_radius_m;
  const double power_force = 2.0 * p.motor_power_max_w / std::max(speed_mps, 0.1);
  const double fade_band = kTopSpeedFadeShare * p.top_speed_mps;
  const double fade = std::clamp((p.top_speed_mps - speed_mps) / fade_band, 0.0, 1.0);
  return std::min(torque_force, power_force) * fade;
}

int VehicleModel::advance_to(std::int64_t now_ns, const ActuatorInputs& inputs) noexcept {
  int steps = 0;
  while (state_.time_ns + step_ns_ <= now_ns) {
    step(inputs);
    ++steps;
  }
  return steps;
}

void VehicleModel::step(const ActuatorInputs& in) noexcept {
  const auto& p = params_;
  auto& s = state_;
  const double dt = p.step_s;

  // Actuators. Steering: the position loop acts like a first-order lag, slewed by the motor.
  const double steer_target =
      std::clamp(std::isfinite(in.steer_target_rad) ? in.steer_target_rad : 0.0, -p.steer_lock_rad,
                 p.steer_lock_rad);
  const double steer_rate = std::clamp((steer_target - s.steer_rad) / p.steer_lag_s,
                                       -p.steer_rate_max_radps, p.steer_rate_max_radps);
  // Exact first-order updates are stable for any lag; Euler would overshoot when lag < dt.
  const double steer_step = steer_rate * dt;
  s.steer_rad = std::abs(steer_step) >= std::abs(steer_target - s.steer_rad)
                    ? steer_target
                    : s.steer_rad + steer_step;
  const double throttle_target = in.drive_power ? clamp01(in.throttle_frac) : 0.0;
  s.drive_frac += (throttle_target - s.drive_frac) * (1.0 - std::exp(-dt / p.motor_lag_s));
  s.brake_frac += (clamp01(in.brake_frac) - s.brake_frac) * (1.0 - std::exp(-dt / p.brake_lag_s));

  // Longitudinal forces along body x (resistances oppose motion, never cause it).
  const double v = std::max(s.vx_mps, 0.0);
  s.drive_force_n = s.drive_frac * max_drive_force_n(v);
  s.brake_force_n = s.brake_frac * p.brake_force_max_n;
  const double resist = s.brake_force_n + p.rolling_resistance * p.mass_kg * kGravity +
                        0.5 * p.air_density_kgpm3 * p.drag_area_m2 * v * v;
  const double fx =
      v > kStopSpeed ? s.drive_force_n - resist : std::max(0.0, s.drive_force_n - resist);

  const double a = p.cg_to_front_m;
  const double b = p.wheelbase_m - a;
  const double delta = s.steer_rad;
  const double cos_d = std::cos(delta);
  const double sin_d = std::sin(delta);

  // Kinematic derivatives in the same (vx, vy, r) state, so the two can be blended smoothly:
  // vy = vx tan(delta) b / L and r = vx tan(delta) / L differentiated in time.
  const double tan_d = std::tan(delta);
  const double ax_kin = fx / p.mass_kg;
  const double ddelta = steer_step / dt;
  const double dtan = ddelta / (cos_d * cos_d);
  const double dvy_kin = (dtan * v + tan_d * ax_kin) * b / p.wheelbase_m;
  const double dr_kin = (dtan * v + tan_d * ax_kin) / p.wheelbase_m;

  // Dynamic derivatives (linear tyres, lateral force capped at mu times axle load).
  const double w = std::clamp(
      (v - p.kinematic_below_mps) / (p.dynamic_above_mps - p.kinematic_below_mps), 0.0, 1.0);
  double dvx_dyn = ax_kin, dvy_dyn = 0, dr_dyn = 0;
  if (w > 0) {
    const double alpha_f = delta - std::atan2(s.vy_mps + a * s.yaw_rate_radps, v);
    const double alpha_r = -std::atan2(s.vy_mps - b * s.yaw_rate_radps, v);
    const double load_f = p.mass_kg * kGravity * b / p.wheelbase_m;
    const double load_r = p.mass_kg * kGravity * a / p.wheelbase_m;
    const double fyf =
        std::clamp(p.cornering_stiffness_front_npr * alpha_f, -p.friction_coefficient * load_f,
                   p.friction_coefficient * load_f);
    const double fyr =
        std::clamp(p.cornering_stiffness_rear_npr * alpha_r, -p.friction_coefficient * load_r,
                   p.friction_coefficient * load_r);
    dvx_dyn = (fx - fyf * sin_d) / p.mass_kg + s.vy_mps * s.yaw_rate_radps;
    dvy_dyn = (fyr + fyf * cos_d) / p.mass_kg - v * s.yaw_rate_radps;
    dr_dyn = (a * fyf * cos_d - b * fyr) / p.yaw_inertia_kgm2;
  }
  const double dvx = w * dvx_dyn + (1 - w) * ax_kin;
  const double dvy = w * dvy_dyn + (1 - w) * dvy_kin;
  const double dr = w * dr_dyn + (1 - w) * dr_kin;

  // Semi-implicit Euler: velocities first, then the pose with the new velocities.
  s.vx_mps = std::max(0.0, s.vx_mps + dvx * dt);
  s.vy_mps += dvy * dt;
  s.yaw_rate_radps += dr * dt;
  if (w == 0) {
    // Pure kinematic: lateral velocity and yaw rate follow the steering exactly (no drift).
    s.vy_mps = s.vx_mps * tan_d * b / p.wheelbase_m;
    s.yaw_rate_radps = s.vx_mps * tan_d / p.wheelbase_m;
  }
  s.yaw_rad = std::remainder(s.yaw_rad + s.yaw_rate_radps * dt, 2.0 * M_PI);
  const double cy = std::cos(s.yaw_rad);
  const double sy = std::sin(s.yaw_rad);
  s.x_m += (s.vx_mps * cy - s.vy_mps * sy) * dt;
  s.y_m += (s.vx_mps * sy + s.vy_mps * cy) * dt;
  s.ax_body_mps2 = dvx - s.vy_mps * s.yaw_rate_radps;
  s.ay_body_mps2 = dvy + s.vx_mps * s.yaw_rate_radps;
  s.blend_fraction = w;
  s.time_ns += step_ns_;
}

}  // namespace fsae::sim
