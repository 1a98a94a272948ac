#include "control/trajectory/route_curve.hpp"

#include <algorithm>
#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::trajectory {

namespace {

struct Hermite {
  map::EnuPoint p1, t1, p2, t2;
  [[nodiscard]] map::EnuPoint at(double u, int derivative) const {
    double a = 0, b = 0, c = 0, d = 0;  // weights of p1, t1, p2, t2
    const double u2 = u * u, u3 = u2 * u;
    if (derivative == 0) {
      a = 2 * u3 - 3 * u2 + 1, b = u3 - 2 * u2 + u, c = -2 * u3 + 3 * u2, d = u3 - u2;
    } else if (derivative == 1) {
      a = 6 * u2 - 6 * u, b = 3 * u2 - 4 * u + 1, c = -6 * u2 + 6 * u, d = 3 * u2 - 2 * u;
    } else {
      a = 12 * u - 6, b = 6 * u - 4, c = -12 * u + 6, d = 6 * u - 2;
    }
    return {a * p1.east_m + b * t1.east_m + c * p2.east_m + d * t2.east_m,
            a * p1.north_m + b * t1.north_m + c * p2.north_m + d * t2.north_m};
  }
};

// The tangent at b between neighbours a and c, for the segment of length seg_m leaving or
// entering b: (c - a) scaled by seg_m / (|ab| + |bc|). A missing neighbour is b itself.
map::EnuPoint tangent(const map::EnuPoint& a, const map::EnuPoint& b, const map::EnuPoint& c,
                      double seg_m) {
  const double span = distance_m(a, b) + distance_m(b, c);
  if (span < 1e-9) return {0.0, 0.0};
  const double k = seg_m / span;
  return {(c.east_m - a.east_m) * k, (c.north_m - a.north_m) * k};
}

}  // namespace

RoutePoint nearest_on_route(const map::Map& m, const ProgressState& s, const map::EnuPoint& p) {
  RoutePoint r;
  const std::size_t n = m.waypoint_count;
  if (s.finished || s.next >= n) return r;
  const map::EnuPoint p1 = previous_point(m, s), p2 = m.waypoints[s.next].pos;
  // The waypoint before p1, when p1 is a waypoint with one before it.
  map::EnuPoint p0 = p1;
  const bool from_waypoint = s.next > 0 || (m.closed && (s.laps > 0 || s.first != 0));
  if (from_waypoint) {
    const std::size_t i1 = s.next > 0 ? s.next - 1 : n - 1;
    if (i1 > 0) {
      p0 = m.waypoints[i1 - 1].pos;
    } else if (m.closed && n > 2) {
      p0 = m.waypoints[n - 1].pos;
    }
  }
  map::EnuPoint p3 = p2;
  if (s.next + 1 < n) {
    p3 = m.waypoints[s.next + 1].pos;
  } else if (m.closed && n > 2) {
    p3 = m.waypoints[0].pos;
  }
  const double seg_m = distance_m(p1, p2);
  if (seg_m < 1e-6) return r;
  const Hermite h{p1, tangent(p0, p1, p2, seg_m), p2, tangent(p1, p2, p3, seg_m)};
  // Newton on (P(u) - p) . P'(u) = 0 from the projection onto the chord.
  const double ce = p2.east_m - p1.east_m, cn = p2.north_m - p1.north_m;
  double u = std::clamp(
      ((p.east_m - p1.east_m) * ce + (p.north_m - p1.north_m) * cn) / (seg_m * seg_m), 0.0, 1.0);
  for (int iter = 0; iter < 4; ++iter) {
    const map::EnuPoint q = h.at(u, 0), d1 = h.at(u, 1), d2 = h.at(u, 2);
    const double de = q.east_m - p.east_m, dn = q.north_m - p.north_m;
    const double f = de * d1.east_m + dn * d1.north_m;
    const double df =
        d1.east_m * d1.east_m + d1.north_m * d1.north_m + de * d2.east_m + dn * d2.north_m;
    if (df <= 1e-9) break;
    u = std::clamp(u - f / df, 0.0, 1.0);
  }
  const map::EnuPoint q = h.at(u, 0), d1 = h.at(u, 1), d2 = h.at(u, 2);
  const double speed = std::hypot(d1.east_m, d1.north_m);
  if (speed < 1e-9) return r;
  r.valid = true;
  r.u = u;
  r.heading_rad = bearing_of(d1.east_m, d1.north_m);
  // x'y'' - y'x'' is positive turning anticlockwise (left) in east-north.
  r.curvature_1pm = -(d1.east_m * d2.north_m - d1.north_m * d2.east_m) / (speed * speed * speed);
  r.cross_track_m =
      (d1.east_m * (p.north_m - q.north_m) - d1.north_m * (p.east_m - q.east_m)) / speed;
  return r;
}

}  // namespace fsae::control::trajectory
