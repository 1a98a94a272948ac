#include "line_follower.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace fsae::control::racing::test {
namespace {

constexpr double kG = 9.81;
constexpr double kLateralGainRadpm = 0.15;  // steer per metre off the line
constexpr double kHeadingGain = 0.8;        // steer per radian of heading error
constexpr double kSpeedGainPs = 2.0;        // acceleration per m/s of speed error

// Where the car is along the line: a forward search from the last segment (perfect state
// moves at most a few segments per step), the projection onto it, and the line there.
struct LineTracker {
  const LapBound& b;
  const std::vector<double>& station;  // at each point, and the line's end
  std::size_t seg = 0;
  double laps_m = 0;  // whole laps completed, in metres
  std::size_t n() const { return b.line.east_m.size(); }
  std::size_t segments() const { return b.line.segment_m.size(); }

  struct Where {
    double station_m, offset_m, heading_rad;
  };
  Where locate(double x, double y) {
    Where best{};
    double best_d2 = 1e18;
    std::size_t best_seg = seg;
    for (std::size_t k = 0; k < 20; ++k) {
      std::size_t i = seg + k;
      if (i >= segments()) {
        if (!b.line.closed) break;
        i -= segments();
      }
      const std::size_t j = (i + 1) % n();
      const double ax = b.line.east_m[i], ay = b.line.north_m[i];
      const double dx = b.line.east_m[j] - ax, dy = b.line.north_m[j] - ay;
      const double len2 = dx * dx + dy * dy;
      const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0);
      const double px = ax + t * dx, py = ay + t * dy;
      const double d2 = (x - px) * (x - px) + (y - py) * (y - py);
      if (d2 < best_d2) {
        best_d2 = d2;
        best_seg = i;
        const double len = std::sqrt(len2);
        best.station_m = station[i] + t * len;
        best.offset_m = (dx * (y - ay) - dy * (x - ax)) / len;
        best.heading_rad = std::atan2(dy, dx);
      }
    }
    if (best_seg < seg) laps_m += b.line.length_m;
    seg = best_seg;
    best.station_m += laps_m;
    return best;
  }
};

// Linear interpolation of a per-point value at a station (wrapping on a closed line).
double at_station(const LapBound& b, const std::vector<double>& station,
                  const std::vector<double>& values, double s) {
  const double length = b.line.length_m;
  if (b.line.closed) s = std::fmod(std::fmod(s, length) + length, length);
  s = std::clamp(s, 0.0, length);
  const auto segments = static_cast<std::ptrdiff_t>(b.line.segment_m.size());
  const std::ptrdiff_t i = std::clamp<std::ptrdiff_t>(
      std::upper_bound(station.begin(), station.end(), s) - station.begin() - 1, 0, segments - 1);
  const auto k = static_cast<std::size_t>(i);
  const double t = std::clamp((s - station[k]) / b.line.segment_m[k], 0.0, 1.0);
  return values[k] + t * (values[(k + 1) % values.size()] - values[k]);
}

}  // namespace

LineDrive drive_bound(const LapBound& b, const sim::VehicleParams& p, const sim::Track& track,
                      double car_width_m) {
  LineDrive r;
  r.bound_s = b.profile.lap_time_s;
  sim::VehicleModel car(p);
  const double a = p.cg_to_front_m, rear = p.wheelbase_m - a;
  // Understeer gradient of the linear tyres (rad per m/s^2 of lateral acceleration).
  const double understeer =
      p.mass_kg / p.wheelbase_m *
      (rear / p.cornering_stiffness_front_npr - a / p.cornering_stiffness_rear_npr);
  const auto steer_for = [&](double kappa, double v) {
    return std::atan(p.wheelbase_m * kappa) + understeer * v * v * kappa;
  };
  const double v0 = b.profile.speed_mps[0];
  sim::VehicleState start;
  start.x_m = b.line.east_m[0];
  start.y_m = b.line.north_m[0];
  start.yaw_rad = std::atan2(b.line.north_m[1] - start.y_m, b.line.east_m[1] - start.x_m);
  start.vx_mps = v0;
  start.yaw_rate_radps = v0 * b.line.curvature_1pm[0];
  start.steer_rad = steer_for(b.line.curvature_1pm[0], v0);
  car.reset(start);

  std::vector<double> station{0.0};
  for (const double ds : b.line.segment_m) station.push_back(station.back() + ds);
  LineTracker tracker{b, station};
  // Previews: the steering's lag twice over (its first-order lag plus the rate limit at a
  // corner's entry; measured 2026-12-21: one lag left 0.10 / 0.12 m off the line on the paper
  // loop / autocross, two 0.05 / 0.05 m), the brakes' lag once (two braked later: 0.22 m off).
  const double steer_preview_s = 2.0 * p.steer_lag_s;
  const double speed_preview_s = p.brake_lag_s;
  const double limit_s = 3.0 * r.bound_s + 10.0;
  double prev_station = 0, prev_time = 0;
  while (static_cast<double>(car.state().time_ns) * 1e-9 < limit_s) {
    const auto& s = car.state();
    const double v = std::max(s.vx_mps, 0.0);
    const auto w = tracker.locate(s.x_m, s.y_m);
    if (w.station_m >= b.line.length_m) {
      // Interpolate the crossing between the last two steps.
      const double t = static_cast<double>(s.time_ns) * 1e-9;
      r.lap_time_s = prev_time + (b.line.length_m - prev_station) / (w.station_m - prev_station) *
                                     (t - prev_time);
      r.completed = true;
      break;
    }
    prev_station = w.station_m;
    prev_time = static_cast<double>(s.time_ns) * 1e-9;
    r.max_off_line_m = std::max(r.max_off_line_m, std::abs(w.offset_m));
    const auto edge = track.locate(s.x_m, s.y_m);
    r.min_edge_clearance_m = std::min(
        r.min_edge_clearance_m, edge.half_width_m - std::abs(edge.offset_m) - 0.5 * car_width_m);
    r.peak_lat_g = std::max(r.peak_lat_g, std::abs(s.ay_body_mps2) / kG);
    r.peak_long_g = std::max(r.peak_long_g, std::abs(s.ax_body_mps2) / kG);

    // Steering: the curvature the actuator will be at, plus the correction. The sideslip the
    // car holds in a steady bend is not a heading error: with linear tyres it is
    // kappa (b - m a v^2 / (L C_r)) (the kinematic b kappa at low speed; at 12 m/s on a 10 m
    // radius the nose points 2 deg into the bend, where the kinematic rule says 4 deg out).
    const double kappa_ahead =
        at_station(b, station, b.line.curvature_1pm, w.station_m + v * steer_preview_s);
    const double kappa_here = at_station(b, station, b.line.curvature_1pm, w.station_m);
    const double dynamic_share = std::clamp(
        (v - p.kinematic_below_mps) / (p.dynamic_above_mps - p.kinematic_below_mps), 0.0, 1.0);
    const double slip = kappa_here * (rear - dynamic_share * p.mass_kg * a * v * v /
                                                 (p.wheelbase_m * p.cornering_stiffness_rear_npr));
    const double heading_err = std::remainder(s.yaw_rad + slip - w.heading_rad, 2 * M_PI);
    sim::ActuatorInputs in;
    in.steer_target_rad =
        steer_for(kappa_ahead, v) - kLateralGainRadpm * w.offset_m - kHeadingGain * heading_err;

    // Speed: the profile's acceleration ahead by the actuators' lag, drag and rolling added.
    const double ahead = w.station_m + v * speed_preview_s;
    const double v_ref = at_station(b, station, b.profile.speed_mps, w.station_m);
    const double a_ref = at_station(b, station, b.profile.long_accel_mps2, ahead);
    const double resist =
        0.5 * p.air_density_kgpm3 * p.drag_area_m2 * v * v + p.rolling_resistance * p.mass_kg * kG;
    const double force = p.mass_kg * (a_ref + kSpeedGainPs * (v_ref - v)) + resist;
    if (force >= 0) {
      in.throttle_frac = force / car.max_drive_force_n(v);
    } else {
      in.brake_frac = -force / p.brake_force_max_n;
    }
    car.step(in);
  }
  return r;
}

}  // namespace fsae::control::racing::test
