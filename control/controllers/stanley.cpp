#include "control/controllers/stanley.hpp"

#include <algorithm>
#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::controllers {

double stanley_step(const StanleyConfig& c, StanleyState& s, double path_heading_rad,
                    double heading_rad, double cross_track_m, double speed_mps, double dt_s) {
  if (!std::isfinite(cross_track_m) || !std::isfinite(speed_mps) || !std::isfinite(heading_rad)) {
    return s.output;
  }
  s.heading_term_rad = wrap_pi(path_heading_rad - heading_rad);
  // Left of the path (positive e) needs a right (positive) correction.
  s.cross_track_term_rad =
      std::atan2(c.gain_per_s * cross_track_m, c.softening_mps + std::max(0.0, speed_mps));
  const double wanted =
      std::clamp((s.heading_term_rad + s.cross_track_term_rad) / c.max_steer_angle_rad, -1.0, 1.0);
  double out = wanted;
  if (c.rate_limit_per_s > 0.0 && dt_s > 0.0) {
    const double step = c.rate_limit_per_s * dt_s;
    out = std::clamp(wanted, s.output - step, s.output + step);
  }
  s.output = out;
  return out;
}

}  // namespace fsae::control::controllers
