#include "control/trajectory/speed_profile.hpp"

#include <algorithm>
#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::trajectory {

double menger_curvature_1pm(const map::EnuPoint& a, const map::EnuPoint& b,
                            const map::EnuPoint& c) {
  const double ab = distance_m(a, b);
  const double bc = distance_m(b, c);
  const double ca = distance_m(c, a);
  const double denom = ab * bc * ca;
  if (denom < 1e-9) return 0.0;
  const double cross = (b.east_m - a.east_m) * (c.north_m - a.north_m) -
                       (b.north_m - a.north_m) * (c.east_m - a.east_m);
  return 2.0 * std::abs(cross) / denom;
}

void build_speed_profile(const map::Map& m, const SpeedConfig& c, SpeedProfile& out) {
  const std::size_t n = m.waypoint_count;
  out.count = n;
  if (n == 0) return;
  const auto span = static_cast<std::size_t>(std::max(1, c.curvature_span));
  for (std::size_t i = 0; i < n; ++i) {
    double k = 0.0;
    if (m.closed && n >= 3) {
      const std::size_t s = std::min(span, (n - 1) / 2);
      k = menger_curvature_1pm(m.waypoints[(i + n - s) % n].pos, m.waypoints[i].pos,
                               m.waypoints[(i + s) % n].pos);
    } else if (i > 0 && i + 1 < n) {
      const std::size_t s = std::min({span, i, n - 1 - i});
      k = menger_curvature_1pm(m.waypoints[i - s].pos, m.waypoints[i].pos, m.waypoints[i + s].pos);
    }
    out.curvature_1pm[i] = k;
    double v = c.max_speed_mps;
    if (k > 1e-9) v = std::min(v, std::sqrt(c.lateral_accel_mps2 / k));
    if (m.waypoints[i].speed_limit_mps > 0.0) v = std::min(v, m.waypoints[i].speed_limit_mps);
    out.speed_mps[i] = v;
  }
  if (!m.closed) out.speed_mps[n - 1] = 0.0;
  // v_i <= sqrt(v_i+1^2 + 2 a d): a lap needs two passes for the wrap to reach every waypoint.
  const std::size_t passes = m.closed ? 2 : 1;
  for (std::size_t pass = 0; pass < passes; ++pass) {
    for (std::size_t j = n; j-- > 0;) {
      std::size_t after = j + 1;
      if (after == n) {
        if (!m.closed) continue;
        after = 0;
      }
      const double d = distance_m(m.waypoints[j].pos, m.waypoints[after].pos);
      const double reachable =
          std::sqrt(out.speed_mps[after] * out.speed_mps[after] + 2.0 * c.decel_mps2 * d);
      out.speed_mps[j] = std::min(out.speed_mps[j], reachable);
    }
  }
}

double desired_speed_mps(const SpeedProfile& p, const SpeedConfig& c, std::size_t next,
                         double distance_to_next_m) {
  if (next >= p.count) return 0.0;
  const double v_next = p.speed_mps[next];
  const double braking =
      std::sqrt(v_next * v_next + 2.0 * c.decel_mps2 * std::max(0.0, distance_to_next_m));
  return std::max(c.creep_speed_mps, std::min(c.max_speed_mps, braking));
}

namespace {

// planned_accel_mps2 on the segment that ends at `next`, d_m before it.
double segment_accel_mps2(const SpeedProfile& p, const map::Map& m, std::size_t n, std::size_t next,
                          double d_m, double decel_mps2, double top_mps) {
  const double v_next = p.speed_mps[next];
  const double braking = std::sqrt(v_next * v_next + 2.0 * decel_mps2 * d_m);
  if (braking >= top_mps || (next == 0 && !(m.closed && n > 1))) return 0.0;
  const std::size_t prev = next > 0 ? next - 1 : n - 1;
  const double v_prev = p.speed_mps[prev];
  if (v_next > v_prev) {
    const double length_m = distance_m(m.waypoints[prev].pos, m.waypoints[next].pos);
    return length_m > 1e-6 ? (v_next * v_next - v_prev * v_prev) / (2.0 * length_m) : 0.0;
  }
  return braking < v_prev ? -decel_mps2 : 0.0;
}

}  // namespace

double planned_accel_mps2(const SpeedProfile& p, const map::Map& m, std::size_t next,
                          double distance_to_next_m, double ahead_m, double decel_mps2,
                          double top_mps) noexcept {
  const std::size_t n = std::min(p.count, m.waypoint_count);
  if (next >= n || !std::isfinite(distance_to_next_m) || !std::isfinite(ahead_m)) return 0.0;
  double d_m = std::max(0.0, distance_to_next_m) - std::max(0.0, ahead_m);
  if (d_m < 0.0) {
    // Past `next`: on the segment after it (the end of an open map stays at its last point).
    const std::size_t after = next + 1 < n ? next + 1 : (m.closed && n > 1 ? 0 : next);
    if (after != next) {
      d_m += distance_m(m.waypoints[next].pos, m.waypoints[after].pos);
      next = after;
    }
  }
  return segment_accel_mps2(p, m, n, next, std::max(0.0, d_m), decel_mps2, top_mps);
}

}  // namespace fsae::control::trajectory
