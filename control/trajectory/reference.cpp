#include "control/trajectory/reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::trajectory {

Reference compute_reference(const map::Map& m, const ReferenceConfig& c, const ProgressState& s,
                            const map::EnuPoint& car, const map::EnuPoint& axle,
                            PseudoTimeSpline& scratch) {
  Reference r;
  if (s.finished || s.next >= m.waypoint_count) return r;
  std::array<map::EnuPoint, kMaxKnots> knots{};
  std::size_t n = 0;
  knots[n++] = car;
  const auto ahead =
      static_cast<std::size_t>(std::clamp(c.spline_waypoints, 1, int{kMaxKnots} - 1));
  for (std::size_t k = 0; k < ahead; ++k) {
    std::size_t i = s.next + k;
    if (i >= m.waypoint_count) {
      if (!m.closed) break;
      i %= m.waypoint_count;
    }
    knots[n++] = m.waypoints[i].pos;
  }
  // Pseudo-time at 1 m/s: t in seconds equals chord metres, so the look-ahead is in metres.
  scratch.fit(knots.data(), n, 1.0);
  const map::EnuPoint next = m.waypoints[s.next].pos;
  r.distance_to_next_m = distance_m(car, next);
  if (scratch.valid()) {
    const double t = std::min(c.lookahead_m, scratch.end_time_s());
    const map::EnuPoint v = scratch.velocity(t);
    r.bearing_rad = bearing_of(v.east_m, v.north_m);
    r.curvature_1pm = scratch.curvature_1pm(t);
  } else {
    // The car sits on the next waypoint and nothing follows it: keep the way to it.
    r.bearing_rad = bearing_of(next.east_m - car.east_m, next.north_m - car.north_m);
  }
  const RoutePoint on_route = nearest_on_route(m, s, axle);
  if (on_route.valid) {
    r.path_heading_rad = on_route.heading_rad;
    r.path_curvature_1pm = on_route.curvature_1pm;
    r.cross_track_m = on_route.cross_track_m;
  } else {
    r.path_heading_rad = r.bearing_rad;
  }
  r.valid = true;
  return r;
}

}  // namespace fsae::control::trajectory
