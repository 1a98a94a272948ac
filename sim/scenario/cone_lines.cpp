#include "sim/scenario/cone_lines.hpp"

#include <cmath>

namespace fsae::sim {

std::vector<Obstacle> cone_lines(const Track& track, const ConeLines& c) {
  std::vector<Obstacle> out;
  if (c.spacing_m <= 0 || track.empty()) return out;
  // A closed track's last cone stops short of the first; an open one's reaches the end.
  const double end_m = track.closed() ? track.length_m() - 0.5 * c.spacing_m : track.length_m();
  const auto crowded = [&](double e, double n) {
    for (const Obstacle& o : out) {
      if (std::hypot(o.east_m - e, o.north_m - n) < 0.5 * c.spacing_m) return true;
    }
    return false;
  };
  for (const double side : {1.0, -1.0}) {  // left, right
    for (double s = 0; s <= end_m + 1e-9; s += c.spacing_m) {
      double e = 0, n = 0, yaw = 0;
      track.pose_at(s, e, n, yaw);
      const double le = -std::sin(yaw) * side, ln = std::cos(yaw) * side;  // outwards
      // This side's width, from a point just off the centre line on it.
      const double half_m = track.locate(e + 0.01 * le, n + 0.01 * ln).half_width_m;
      const double ce = e + (half_m + c.outside_m) * le, cn = n + (half_m + c.outside_m) * ln;
      const TrackWhere at = track.locate(ce, cn);
      if (std::fabs(at.offset_m) < at.half_width_m + 0.5 * c.outside_m) continue;  // on the road
      if (crowded(ce, cn)) continue;
      Obstacle o;
      o.east_m = ce;
      o.north_m = cn;
      o.length_m = o.width_m = c.base_m;
      o.height_m = c.height_m;
      o.yaw_rad = yaw;
      o.classification = 1;  // IBEO: unknown small
      out.push_back(o);
    }
  }
  return out;
}

}  // namespace fsae::sim
