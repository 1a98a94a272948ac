#include "control/trajectory/grip_speed.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/controllers/angle.hpp"
#include "control/racing/qss_profile.hpp"

namespace fsae::control::trajectory {

using config::real;

const config::Section<GripSpeedParams>& grip_speed_section() {
  using P = GripSpeedParams;
  static const config::Section<P> s{
      "control.grip",
      {// Curvature stays the default: the safety case (issue 17 item 6: STOP and every kill at
       // race pace) is not yet proven at the grip rule's speeds.
       config::text("rule", &P::rule, "curvature", {"curvature", "grip"},
                    "Speed profile: [control.speed]'s curvature rule, or the grip limit "
                    "(friction circle, motor power, brakes of [vehicle.dynamics])"),
       real("grip_fraction", &P::grip_fraction, "", 0.05, 1, 0.8,
            "Share of mu * g the grip rule plans with (the g-g diagram's radius)"),
       // The ESKF's sigma with RTK is a few cm, with the consumer GPS 0.5-1.5 m
       // (estimation/eskf): full grip with RTK, less as the map-relative position blurs.
       real("sigma_good_m", &P::sigma_good_m, "m", 0, 10, 0.3,
            "Position sigma at or below which the whole grip fraction is used"),
       real("sigma_poor_m", &P::sigma_poor_m, "m", 0.01, 50, 2.0,
            "Position sigma at or above which only poor_fraction of it is used"),
       real("poor_fraction", &P::poor_fraction, "", 0.1, 1, 0.6,
            "Share of the grip fraction kept where localisation is poor")}};
  return s;
}

racing::CarLimits car_limits(const config::VehicleDynamics& d, double wheelbase_m) {
  racing::CarLimits c;
  c.mass_kg = d.mass_kg;
  c.friction_coefficient = d.friction_coefficient;
  c.motor_torque_max_nm = d.motor_torque_max_nm;
  c.motor_count = config::kDrivenMotors;
  c.motor_gear_ratio = d.motor_gear_ratio;
  c.motor_power_max_w = d.motor_power_max_w;
  c.wheel_radius_m = d.wheel_radius_m;
  c.top_speed_mps = d.top_speed_mps;
  c.brake_force_max_n = d.brake_force_max_n;
  c.drag_area_m2 = d.drag_area_m2;
  c.air_density_kgpm3 = d.air_density_kgpm3;
  c.rolling_resistance = d.rolling_resistance;
  c.wheelbase_m = wheelbase_m;
  c.steer_lock_rad = d.steer_lock_rad;
  return c;
}

map::Status make_grip_speed_config(const GripSpeedParams& p, const racing::CarLimits& car,
                                   GripSpeedConfig& out) {
  if (p.sigma_poor_m <= p.sigma_good_m) {
    return map::Status::failure(
        "control.grip.sigma_poor_m must be above control.grip.sigma_good_m");
  }
  try {
    racing::check_car_limits(car);
  } catch (const std::invalid_argument& e) {
    return map::Status::failure(std::string("vehicle.dynamics: ") + e.what());
  }
  out.rule = p.rule == "grip" ? SpeedRule::grip : SpeedRule::curvature;
  out.grip_fraction = p.grip_fraction;
  out.sigma_good_m = p.sigma_good_m;
  out.sigma_poor_m = p.sigma_poor_m;
  out.poor_fraction = p.poor_fraction;
  out.decel_mps2 = std::min(p.grip_fraction * car.friction_coefficient * racing::kGravityMps2,
                            car.brake_force_max_n / car.mass_kg);
  out.top_speed_mps = car.top_speed_mps;
  return map::Status::success();
}

map::Status build_grip_profile(const map::Map& m, const SpeedConfig& c,
                               const racing::CarLimits& car, const GripSpeedConfig& g,
                               SpeedProfile& out) {
  // The curvature rule's pass fills the curvatures (same span, same wrap) and its own speeds,
  // replaced below.
  build_speed_profile(m, c, out);
  const std::size_t n = m.waypoint_count;
  if (n < 2) return map::Status::success();
  const std::size_t segments = m.closed ? n : n - 1;
  std::vector<double> curvature(out.curvature_1pm.begin(),
                                out.curvature_1pm.begin() + static_cast<std::ptrdiff_t>(n));
  std::vector<double> segment_m(segments);
  for (std::size_t i = 0; i < segments; ++i) {
    segment_m[i] = distance_m(m.waypoints[i].pos, m.waypoints[(i + 1) % n].pos);
  }
  racing::ProfileOptions o;
  o.closed = m.closed;
  o.grip_fraction = g.grip_fraction;
  o.end_speed_mps = m.closed ? INFINITY : 0.0;
  racing::SpeedProfile qss;
  try {
    racing::compute_qss_profile(curvature, segment_m, car, o, qss);
  } catch (const std::invalid_argument& e) {
    return map::Status::failure(std::string("grip speed profile: ") + e.what());
  }
  for (std::size_t i = 0; i < n; ++i) {
    double v = qss.speed_mps[i];
    if (m.waypoints[i].speed_limit_mps > 0.0) v = std::min(v, m.waypoints[i].speed_limit_mps);
    out.speed_mps[i] = v;
  }
  // A waypoint's own limit is reached by braking at decel_mps2 (two passes wrap a lap).
  for (std::size_t pass = 0; pass < (m.closed ? 2u : 1u); ++pass) {
    for (std::size_t j = segments; j-- > 0;) {
      const std::size_t after = (j + 1) % n;
      const double reachable = std::sqrt(out.speed_mps[after] * out.speed_mps[after] +
                                         2.0 * g.decel_mps2 * segment_m[j]);
      out.speed_mps[j] = std::min(out.speed_mps[j], reachable);
    }
  }
  return map::Status::success();
}

double confidence_fraction(const GripSpeedConfig& g, double sigma_m) noexcept {
  if (!std::isfinite(sigma_m)) return g.poor_fraction;
  const double t =
      std::clamp((sigma_m - g.sigma_good_m) / (g.sigma_poor_m - g.sigma_good_m), 0.0, 1.0);
  return 1.0 - t * (1.0 - g.poor_fraction);
}

double grip_desired_speed_mps(const SpeedProfile& p, const SpeedConfig& c, const GripSpeedConfig& g,
                              std::size_t next, double distance_to_next_m,
                              double position_sigma_m) noexcept {
  if (next >= p.count) return 0.0;
  const double v_next = p.speed_mps[next];
  const double braking =
      std::sqrt(v_next * v_next + 2.0 * g.decel_mps2 * std::max(0.0, distance_to_next_m));
  const double v =
      std::min(g.top_speed_mps, braking) * std::sqrt(confidence_fraction(g, position_sigma_m));
  return std::max(c.creep_speed_mps, v);
}

}  // namespace fsae::control::trajectory
