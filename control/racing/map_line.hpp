#pragma once
// The racing line of a map (issue 17 item 2): the map's waypoints and road edges as the
// corridor, the lap-time bound's line inside it (compute_lap_bound: the minimum-curvature line,
// or with line_search the fastest of the curvature-length family the car can turn), resampled at
// about the waypoints' own spacing, so the follower tuned on recorded maps (waypoint radius,
// spline span, curvature span) sees a route like the ones it was tuned on. Called when a map is
// made or saved (fsae-map racing-line, the operator's save); the loop's prepare_map then drives
// it. Pure; allocates (off the loop).

#include <string>

#include "control/racing/car_limits.hpp"
#include "control/racing/racing_params.hpp"
#include "msg/map.hpp"

namespace fsae::control::racing {

struct MapLineResult {
  std::string error;      // empty: done
  bool has_line = false;  // false: the map has no edges, so no line (today's behaviour)
  double lap_s = 0;       // the bound's lap on the line (grip_fraction of config)
  double length_m = 0;
  double min_radius_m = 0;
  double min_clearance_m = 0;  // least distance left between the car's side and an edge
  // The error is a waypoint without both edges among edged ones (a recording whose lidar missed
  // an edge): the map is still a centre-line map, unlike a road too narrow or a line too tight.
  bool edges_incomplete = false;
  [[nodiscard]] bool ok() const { return error.empty(); }
};

// Replaces m's racing line. A map with no edge at all gets none. Otherwise every waypoint that
// starts a segment needs both edges, and the error names the first one without; a road
// narrower than the car plus margins, or a line tighter than the car's turning circle, is
// refused with the waypoint, its position and the reason (from make_corridor and
// compute_lap_bound). On an error m has no line.
[[nodiscard]] MapLineResult set_racing_line(msg::Map& m, const CarLimits& car,
                                            const RacingConfig& config);

}  // namespace fsae::control::racing
