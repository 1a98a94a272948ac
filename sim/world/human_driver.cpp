#include "sim/world/human_driver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsae::sim {

const config::Section<HumanDriverParams>& human_driver_section() {
  using P = HumanDriverParams;
  using config::real;
  // Orders of magnitude for a calm driver recording a map, not measured: a steering wander of
  // ~0.6 deg over ~2 s moves the car a few decimetres off the line at 5 m/s; speed within
  // ~5 % over ~4 s; pure pursuit looking ~1 s ahead, as drivers look 1-2 s ahead.
  static const config::Section<P> section{
      "sim.driver",
      {
          real("max_speed_mps", &P::max_speed_mps, "m/s", 0.5, 30.0, 15.0,
               "Fastest speed `driver on` accepts"),
          real("look_ahead_s", &P::look_ahead_s, "s", 0.2, 5.0, 1.0,
               "The person aims at the centre line this far ahead"),
          real("min_look_ahead_m", &P::min_look_ahead_m, "m", 1.0, 30.0, 4.0,
               "Aim point never nearer than this"),
          real("steer_wander_rad", &P::steer_wander_rad, "rad", 0.0, 0.2, 0.01,
               "Steering wander, stationary standard deviation"),
          real("steer_wander_tau_s", &P::steer_wander_tau_s, "s", 0.05, 60.0, 2.0,
               "Steering wander correlation time"),
          real("speed_wander_frac", &P::speed_wander_frac, "", 0.0, 0.5, 0.05,
               "Speed wander, standard deviation as a share of the target"),
          real("speed_wander_tau_s", &P::speed_wander_tau_s, "s", 0.1, 120.0, 4.0,
               "Speed wander correlation time"),
          real("throttle_per_mps", &P::throttle_per_mps, "1/(m/s)", 0.01, 5.0, 0.3,
               "Throttle (or brake) share per m/s of speed error"),
          real("stop_brake_frac", &P::stop_brake_frac, "", 0.05, 1.0, 0.4,
               "Brake share used to stop after `driver off`"),
      }};
  return section;
}

const char* to_string(DriverPhase phase) noexcept {
  switch (phase) {
    case DriverPhase::away:
      return "away";
    case DriverPhase::driving:
      return "driving";
    case DriverPhase::stopping:
      return "stopping";
  }
  return "unknown";
}

DriverCommand parse_driver_command(std::span<const std::string> words, double max_speed_mps) {
  const auto fail = [](const std::string& why) { throw std::invalid_argument("driver: " + why); };
  if (words.size() < 2) fail("expected 'driver on SPEED_MPS' or 'driver off'");
  const std::string& what = words[1];
  if (what == "off") {
    if (words.size() != 2) fail("'driver off' takes no argument");
    return {};
  }
  if (what != "on") fail("expected 'on SPEED_MPS' or 'off', got '" + what + "'");
  if (words.size() != 3) fail("expected 'driver on SPEED_MPS' (one speed in m/s)");
  const std::string& text = words[2];
  double speed = NAN;
  try {
    std::size_t used = 0;
    speed = std::stod(text, &used);
    if (used != text.size()) speed = NAN;
  } catch (const std::exception&) {
    speed = NAN;
  }
  if (!std::isfinite(speed)) fail("speed '" + text + "' is not a number (m/s)");
  if (speed <= 0 || speed > max_speed_mps) {
    char range[64];
    std::snprintf(range, sizeof range, "(0, %g] m/s", max_speed_mps);
    fail("speed " + text + " m/s is out of range " + range);
  }
  return {true, speed};
}

HumanDriver::HumanDriver(const HumanDriverParams& params, std::uint64_t seed)
    : params_(params),
      rng_(seed),
      steer_wander_(params.steer_wander_rad, params.steer_wander_tau_s),
      speed_wander_(params.speed_wander_frac, params.speed_wander_tau_s) {}

void HumanDriver::take_wheel(double speed_mps) {
  if (phase_ == DriverPhase::away) {
    steer_wander_.reset(rng_);
    speed_wander_.reset(rng_);
    last_ns_.reset();
  }
  phase_ = DriverPhase::driving;
  target_mps_ = speed_mps;
}

void HumanDriver::stop_and_let_go() {
  if (phase_ == DriverPhase::driving) phase_ = DriverPhase::stopping;
}

ActuatorInputs HumanDriver::step(std::int64_t now_ns, const VehicleState& s, const Track& track,
                                 const VehicleParams& vehicle) {
  const double dt_s = last_ns_ ? static_cast<double>(now_ns - *last_ns_) * 1e-9 : 0.0;
  last_ns_ = now_ns;
  const double speed = std::hypot(s.vx_mps, s.vy_mps);
  // Pure pursuit on the centre line, with the wander a person's hands add.
  const double look_m = std::max(params_.min_look_ahead_m, params_.look_ahead_s * speed);
  const TrackWhere where = track.locate(s.x_m, s.y_m);
  double aim_e = 0, aim_n = 0, aim_heading = 0;
  track.pose_at(where.station_m + look_m, aim_e, aim_n, aim_heading);
  const double dx = aim_e - s.x_m, dy = aim_n - s.y_m;
  const double left = -std::sin(s.yaw_rad) * dx + std::cos(s.yaw_rad) * dy;
  const double d2 = std::max(dx * dx + dy * dy, 1e-6);
  const double wander = dt_s > 0 ? steer_wander_.step(rng_, dt_s) : steer_wander_.value();
  ActuatorInputs in;
  in.steer_target_rad = std::clamp(std::atan(2.0 * vehicle.wheelbase_m * left / d2) + wander,
                                   -vehicle.steer_lock_rad, vehicle.steer_lock_rad);
  // The end of an open track: brake to a standstill there, as after `driver off`.
  if (!track.closed() && where.station_m + look_m >= track.length_m()) {
    phase_ = DriverPhase::stopping;
  }
  if (phase_ == DriverPhase::stopping) {
    wanted_mps_ = 0;
    in.brake_frac = params_.stop_brake_frac;
    // Standstill: the person lets go; the next tick obeys the Arduino again.
    if (speed < 1e-3) phase_ = DriverPhase::away;
    return in;
  }
  const double factor = dt_s > 0 ? speed_wander_.step(rng_, dt_s) : speed_wander_.value();
  wanted_mps_ = target_mps_ * (1.0 + factor);
  const double u = params_.throttle_per_mps * (wanted_mps_ - speed);
  // Lift off within 0.5 m/s over the speed; brake only beyond it, as a person does.
  in.throttle_frac = std::clamp(u + 0.1, 0.0, 1.0);
  if (u < -0.15) in.brake_frac = std::clamp(-u - 0.15, 0.0, 1.0);
  if (in.brake_frac > 0) in.throttle_frac = 0;
  return in;
}

}  // namespace fsae::sim
