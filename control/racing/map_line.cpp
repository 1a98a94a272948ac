#include "control/racing/map_line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "control/racing/lap_bound.hpp"

namespace fsae::control::racing {
namespace {

// Points every `count` equal steps of arc length along a polyline (closed: back to its start;
// open: both ends kept).
void resample(const RacingLine& line, std::size_t count, msg::Map& m) {
  const std::size_t n = line.east_m.size();
  const double length = line.length_m;
  const std::size_t out_n = line.closed ? count : count + 1;
  m.racing_line_count = 0;
  std::size_t seg = 0;
  double seg_start = 0;
  for (std::size_t k = 0; k < out_n; ++k) {
    const double s = std::min(length, length * static_cast<double>(k) / static_cast<double>(count));
    while (seg + 1 < line.segment_m.size() && seg_start + line.segment_m[seg] < s) {
      seg_start += line.segment_m[seg];
      ++seg;
    }
    const std::size_t a = seg, b = (seg + 1) % n;
    const double u =
        line.segment_m[seg] > 0 ? std::clamp((s - seg_start) / line.segment_m[seg], 0.0, 1.0) : 0.0;
    m.racing_line_points[m.racing_line_count++] = {
        line.east_m[a] + u * (line.east_m[b] - line.east_m[a]),
        line.north_m[a] + u * (line.north_m[b] - line.north_m[a])};
  }
}

}  // namespace

MapLineResult set_racing_line(msg::Map& m, const CarLimits& car, const RacingConfig& config) {
  MapLineResult r;
  m.racing_line_count = 0;
  if (!m.has_edges()) return r;
  const std::size_t n = m.waypoint_count;
  // An open map's last waypoint starts no segment: its edges are not needed.
  const std::size_t starts = m.closed ? n : (n > 0 ? n - 1 : 0);
  TrackInput track;
  track.closed = m.closed;
  // The tracking allowance narrows each side alike, by as much as the road leaves beyond the car
  // and its edge margins (a road with no room to spare is driven on the bound's own corridor).
  std::vector<double> allowance_m(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const msg::Waypoint& w = m.waypoints[i];
    if (i < starts && !(w.left_edge_m > 0 && w.right_edge_m > 0)) {
      r.error = "racing line: waypoint " + std::to_string(i) + " (E " +
                std::to_string(w.pos.east_m) + ", N " + std::to_string(w.pos.north_m) +
                ") has no " + (w.left_edge_m > 0 ? "right" : "left") +
                " road edge (0 = unknown): a line needs both edges at every waypoint";
      r.edges_incomplete = true;
      return r;
    }
    const double spare_m =
        0.5 * (w.left_edge_m + w.right_edge_m - config.car_width_m) - config.edge_margin_m;
    allowance_m[i] = std::clamp(spare_m, 0.0, config.tracking_allowance_m);
    track.points.push_back({w.pos.east_m, w.pos.north_m, w.left_edge_m - allowance_m[i],
                            w.right_edge_m - allowance_m[i]});
  }
  LapBound b;
  try {
    b = compute_lap_bound(track, car, config);
  } catch (const std::invalid_argument& e) {
    // The corridor's "point i" is waypoint i: the track is the map's waypoints in order.
    r.error = std::string("racing line: ") + e.what();
    return r;
  }
  const std::size_t segments = m.closed ? n : n - 1;
  const double spacing_m =
      std::max(config.spacing_m, b.corridor.centre_length_m / static_cast<double>(segments));
  std::size_t count =
      static_cast<std::size_t>(std::max(2.0, std::round(b.line.length_m / spacing_m)));
  count = std::min(count, m.closed ? msg::kMaxRacingLinePoints : msg::kMaxRacingLinePoints - 1);
  resample(b.line, std::max<std::size_t>(count, 3), m);
  r.has_line = true;
  r.lap_s = b.profile.lap_time_s;
  r.length_m = b.line.length_m;
  r.min_radius_m = b.min_radius_m;
  r.min_clearance_m = INFINITY;
  for (std::size_t i = 0; i < b.corridor.points.size(); ++i) {
    const auto& q = b.corridor.points[i];
    const double a = b.line.offset_m[i];
    r.min_clearance_m =
        std::min(r.min_clearance_m, std::min(q.max_offset_m - a, a - q.min_offset_m) +
                                        config.edge_margin_m + allowance_m[q.source_point]);
  }
  return r;
}

}  // namespace fsae::control::racing
