#include "control/map/map_build.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace fsae::control::map {

const char* point_kind_name(PointKind kind) {
  switch (kind) {
    case PointKind::waypoint:
      return "waypoint";
    case PointKind::fence_post:
      return "fence post";
    case PointKind::detected_post:
      return "detected post";
    case PointKind::racing_line_point:
      return "racing line point";
  }
  return "point";
}

Status check_datum(const Datum& datum) {
  if (!valid_geo({datum.lat_deg, datum.lon_deg})) {
    return Status::failure("datum " + std::to_string(datum.lat_deg) + ", " +
                           std::to_string(datum.lon_deg) +
                           " is not a latitude in [-90, 90] and longitude in [-180, 180]");
  }
  if (!std::isfinite(datum.alt_m) || std::abs(datum.alt_m) > 10'000.0) {
    return Status::failure("datum altitude " + std::to_string(datum.alt_m) +
                           " m is outside [-10000, 10000] m");
  }
  return Status::success();
}

Status check_point(const EnuPoint& p) {
  if (!std::isfinite(p.east_m) || !std::isfinite(p.north_m)) {
    return Status::failure("position is not a finite number");
  }
  if (range_m(p) > kMaxRangeFromDatum_m) {
    return Status::failure("position is " + std::to_string(range_m(p)) +
                           " m from the datum (at most " +
                           std::to_string(static_cast<int>(kMaxRangeFromDatum_m)) + " m)");
  }
  return Status::success();
}

Status check_speed_limit(double speed_limit_mps) {
  if (!std::isfinite(speed_limit_mps) || speed_limit_mps < 0.0 ||
      speed_limit_mps > kMaxSpeedLimit_mps) {
    return Status::failure("speed limit " + std::to_string(speed_limit_mps) +
                           " m/s is outside (0, 30] m/s (0 = no limit)");
  }
  return Status::success();
}

Status check_edges(double left_edge_m, double right_edge_m) {
  for (const auto& [side, d] : {std::pair{"left", left_edge_m}, std::pair{"right", right_edge_m}}) {
    if (!std::isfinite(d) || d < 0.0 || d > kMaxEdgeDistance_m) {
      return Status::failure(
          std::string(side) + " edge " + std::to_string(d) + " m is outside (0, " +
          std::to_string(static_cast<int>(kMaxEdgeDistance_m)) + "] m (0 = unknown)");
    }
  }
  return Status::success();
}

Status set_waypoint_edges(Map& m, std::size_t index, double left_edge_m, double right_edge_m) {
  if (index >= m.waypoint_count) {
    return Status::failure("edges for waypoint " + std::to_string(index) + " of " +
                           std::to_string(m.waypoint_count));
  }
  if (Status s = check_edges(left_edge_m, right_edge_m); !s.ok()) return s;
  m.waypoints[index].left_edge_m = left_edge_m;
  m.waypoints[index].right_edge_m = right_edge_m;
  return Status::success();
}

Status append_point(Map& m, PointKind kind, const EnuPoint& p) {
  if (Status s = check_point(p); !s.ok()) return s;
  auto full = [&](std::size_t cap) {
    return Status::failure(std::string("too many ") + point_kind_name(kind) + "s (at most " +
                           std::to_string(cap) + ")");
  };
  switch (kind) {
    case PointKind::waypoint:
      if (m.waypoint_count >= kMaxWaypoints) return full(kMaxWaypoints);
      m.waypoints[m.waypoint_count++] = Waypoint{p, 0.0};
      break;
    case PointKind::fence_post:
      if (m.fence_count >= kMaxFencePosts) return full(kMaxFencePosts);
      m.fence_posts[m.fence_count++] = p;
      break;
    case PointKind::detected_post:
      if (m.detected_count >= kMaxDetectedPosts) return full(kMaxDetectedPosts);
      m.detected_posts[m.detected_count++] = p;
      break;
    case PointKind::racing_line_point:
      if (m.racing_line_count >= kMaxRacingLinePoints) return full(kMaxRacingLinePoints);
      m.racing_line_points[m.racing_line_count++] = p;
      break;
  }
  return Status::success();
}

Status append_waypoint(Map& m, const EnuPoint& p, double speed_limit_mps) {
  if (Status s = check_speed_limit(speed_limit_mps); !s.ok()) return s;
  if (Status s = append_point(m, PointKind::waypoint, p); !s.ok()) return s;
  m.waypoints[m.waypoint_count - 1].speed_limit_mps = speed_limit_mps;
  return Status::success();
}

}  // namespace fsae::control::map
