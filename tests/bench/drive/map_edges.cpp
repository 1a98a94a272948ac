#include "tests/bench/drive/map_edges.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "control/racing/map_line.hpp"

namespace fsae::bench {

namespace {

control::map::EnuPoint nearest(const std::vector<control::map::EnuPoint>& path,
                               control::map::EnuPoint p) {
  double best_d2 = INFINITY;
  control::map::EnuPoint at = p;
  for (const auto& q : path) {
    const double de = q.east_m - p.east_m, dn = q.north_m - p.north_m;
    if (de * de + dn * dn < best_d2) best_d2 = de * de + dn * dn, at = q;
  }
  return at;
}

}  // namespace

void stamp_scenario_edges(const sim::Track& track, const car::adapt::MapFrames& frames,
                          const std::vector<control::map::EnuPoint>& true_path,
                          control::map::Map& m) {
  const auto& pts = track.points();
  std::vector<control::map::EnuPoint> centre;
  centre.reserve(pts.size());
  for (const auto& p : pts) centre.push_back(frames.to_map(p.east_m, p.north_m));
  const std::size_t segments = track.segments();
  for (std::size_t w = 0; w < m.waypoint_count; ++w) {
    const control::map::EnuPoint q = nearest(true_path, m.waypoints[w].pos);
    double best_d2 = INFINITY, offset_m = 0;
    std::size_t best = 0;
    for (std::size_t i = 0; i < segments; ++i) {
      const auto a = centre[i], b = centre[(i + 1) % centre.size()];
      const double se = b.east_m - a.east_m, sn = b.north_m - a.north_m;
      const double l2 = se * se + sn * sn;
      const double t =
          std::clamp(((q.east_m - a.east_m) * se + (q.north_m - a.north_m) * sn) / l2, 0.0, 1.0);
      const double de = q.east_m - a.east_m - t * se, dn = q.north_m - a.north_m - t * sn;
      if (de * de + dn * dn < best_d2) {
        best_d2 = de * de + dn * dn;
        best = i;
        // + left of the direction of travel: the cross product's sign.
        offset_m = std::copysign(std::sqrt(best_d2), se * dn - sn * de);
      }
    }
    const double left_m = std::max(1e-3, pts[best].left_m - offset_m);
    const double right_m = std::max(1e-3, pts[best].right_m + offset_m);
    m.waypoints[w].left_edge_m = std::min(left_m, control::map::kMaxEdgeDistance_m);
    m.waypoints[w].right_edge_m = std::min(right_m, control::map::kMaxEdgeDistance_m);
  }
}

std::string add_racing_line(const sim::Track& track, const car::adapt::MapFrames& frames,
                            const std::vector<control::map::EnuPoint>& true_path,
                            const control::racing::CarLimits& car,
                            const control::racing::RacingConfig& racing, control::map::Map& m) {
  stamp_scenario_edges(track, frames, true_path, m);
  return control::racing::set_racing_line(m, car, racing).error;
}

}  // namespace fsae::bench
