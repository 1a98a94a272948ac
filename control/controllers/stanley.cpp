#include "control/controllers/stanley.hpp"

#include <algorithm>
#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::controllers {

double stanley_step(const StanleyConfig& c, StanleyState& s, const LateralInput& in, double dt_s) {
  if (!all_finite(in)) return s.output;
  const double v = std::max(0.0, in.speed_mps);
  s.heading_term_rad = c.heading_gain * wrap_pi(in.path_heading_rad - in.heading_rad);
  // Left of the path (positive e) needs a right (positive) correction.
  s.cross_track_term_rad = std::atan2(c.gain_per_s * in.cross_track_m, c.softening_mps + v);
  s.feedforward_term_rad = c.feedforward_gain * std::atan(c.wheelbase_m * in.path_curvature_1pm);
  // Turning right faster than the path asks (yaw rate above v x curvature) steers back left.
  s.yaw_damping_term_rad = -c.yaw_rate_gain_s * (in.yaw_rate_radps - v * in.path_curvature_1pm);
  const double wanted_rad =
      s.heading_term_rad + s.cross_track_term_rad + s.feedforward_term_rad + s.yaw_damping_term_rad;
  const double wanted = std::clamp(wanted_rad / c.max_steer_angle_rad, -1.0, 1.0);
  double out = wanted;
  if (c.rate_limit_per_s > 0.0 && dt_s > 0.0) {
    const double step = c.rate_limit_per_s * dt_s;
    out = std::clamp(wanted, s.output - step, s.output + step);
  }
  s.output = out;
  return out;
}

}  // namespace fsae::control::controllers
