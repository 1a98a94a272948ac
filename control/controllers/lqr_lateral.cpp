#include "control/controllers/lqr_lateral.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::controllers {

LqrGainPoint lqr_gains_at(const LqrConfig& c, double speed_mps) noexcept {
  assert(c.count >= 1 && c.count <= kLqrMaxSpeeds && "lqr_gains_at: the table is not designed");
  const LqrGainPoint& first = c.table[0];
  const LqrGainPoint& last = c.table[c.count - 1];
  if (c.count == 1 || speed_mps <= first.speed_mps) return first;
  if (speed_mps >= last.speed_mps) return last;
  // Evenly spaced: the interval is found by division, not by a search.
  const double step_mps = (last.speed_mps - first.speed_mps) / static_cast<double>(c.count - 1);
  const auto i =
      std::min(static_cast<std::size_t>((speed_mps - first.speed_mps) / step_mps), c.count - 2);
  const LqrGainPoint& a = c.table[i];
  const LqrGainPoint& b = c.table[i + 1];
  const double t = std::clamp((speed_mps - a.speed_mps) / (b.speed_mps - a.speed_mps), 0.0, 1.0);
  LqrGainPoint g;
  g.speed_mps = speed_mps;
  for (std::size_t j = 0; j < kLqrStates; ++j) g.k[j] = a.k[j] + t * (b.k[j] - a.k[j]);
  g.steer_per_curvature_rad_m =
      a.steer_per_curvature_rad_m + t * (b.steer_per_curvature_rad_m - a.steer_per_curvature_rad_m);
  g.heading_per_curvature_rad_m =
      a.heading_per_curvature_rad_m +
      t * (b.heading_per_curvature_rad_m - a.heading_per_curvature_rad_m);
  return g;
}

double lqr_step(const LqrConfig& c, LqrState& s, const LqrInput& in, double dt_s) noexcept {
  if (!all_finite(in) || !std::isfinite(in.feedforward_curvature_1pm) || c.count == 0) {
    return s.output;
  }
  const double v = std::max(0.0, in.speed_mps);
  const LqrGainPoint g = lqr_gains_at(c, v);
  // Into the model's left-positive frame: curvature left positive, heading error positive when
  // the car points left of the path (compass headings grow clockwise).
  const double curvature_1pm = -c.feedforward_gain * in.feedforward_curvature_1pm;
  const double e1 = in.cross_track_m;
  const double e2 = wrap_pi(in.path_heading_rad - in.heading_rad);
  const double e2_ss = g.heading_per_curvature_rad_m * curvature_1pm;
  const double steer_ss = g.steer_per_curvature_rad_m * curvature_1pm;
  // The estimate has no lateral velocity: e1's rate is the heading's share of the speed less
  // the sideslip the model holds on this curve (v_y = -v e2_ss), so a car cornering on the path
  // reads no rate.
  const double e1_rate = v * std::sin(e2) - v * e2_ss;
  // Yaw rate is compass (clockwise); the path turns left-positive at v k.
  const double e2_rate = -in.yaw_rate_radps + v * in.path_curvature_1pm;
  const double servo = -s.servo_model_rad;
  // u = u_ss - K (x - x_ss); each term reported right-positive (the command's sign).
  s.feedforward_term_rad = -(steer_ss + g.k[2] * e2_ss + g.k[4] * steer_ss);
  // A large offset is closed at a bounded approach heading: the lateral term is saturated
  // (smoothly, linear near the path) where it would ask more than the heading term gives for
  // max_approach_rad. Unsaturated, a 1 m offset at 15 m/s asks full lock at once, and with the
  // steering's rate limit the loop diverges (tests/control/lqr_lateral_test.cpp).
  double e1_used = e1;
  if (c.max_approach_rad > 0.0 && g.k[0] > 0.0) {
    const double limit_m = c.max_approach_rad * g.k[2] / g.k[0];
    e1_used = limit_m * std::tanh(e1 / limit_m);
  }
  s.lateral_term_rad = g.k[0] * e1_used;
  s.lateral_rate_term_rad = g.k[1] * e1_rate;
  s.heading_term_rad = g.k[2] * e2;
  s.heading_rate_term_rad = g.k[3] * e2_rate;
  s.servo_term_rad = g.k[4] * servo;
  const double wanted_rad = s.feedforward_term_rad + s.lateral_term_rad + s.lateral_rate_term_rad +
                            s.heading_term_rad + s.heading_rate_term_rad + s.servo_term_rad;
  const double wanted = std::clamp(wanted_rad / c.max_steer_angle_rad, -1.0, 1.0);
  double out = wanted;
  if (c.rate_limit_per_s > 0.0 && dt_s > 0.0) {
    const double step = c.rate_limit_per_s * dt_s;
    out = std::clamp(wanted, s.output - step, s.output + step);
  }
  s.output = out;
  // The servo model follows what was commanded, as the design assumed.
  if (dt_s > 0.0 && c.steer_lag_s > 0.0) {
    const double commanded_rad = out * c.max_steer_angle_rad;
    s.servo_model_rad +=
        (commanded_rad - s.servo_model_rad) * (1.0 - std::exp(-dt_s / c.steer_lag_s));
  }
  return out;
}

}  // namespace fsae::control::controllers
