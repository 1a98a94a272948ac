#pragma once
// The route as a smooth curve fixed to the map, for Stanley: a cubic Hermite segment from the
// previous waypoint to the next, its end tangents from the neighbouring waypoints (Catmull-Rom,
// scaled by the chord lengths so uneven spacing does not overshoot). Unlike the paper's spline,
// which starts at the car and so moves with it, this curve does not depend on the car: its
// heading and curvature are continuous through each waypoint, where a straight segment's
// heading jumps by the turn and its offset from a curve's chord (up to 0.3 m on the paper
// loop's 10 m radius turns with 5.5 m spacing) is an error the controller would correct.

#include "control/map/map_types.hpp"
#include "control/trajectory/progress.hpp"

namespace fsae::control::trajectory {

struct RoutePoint {
  bool valid = false;
  double heading_rad = 0.0;    // compass, of the curve at the nearest point
  double curvature_1pm = 0.0;  // positive = turning right (clockwise)
  double cross_track_m = 0.0;  // of the point asked about: positive = left of the curve
  double u = 0.0;              // where on the segment, 0 = previous point .. 1 = next waypoint
};

// The point of the current segment's curve nearest to p (past either end, the end point and
// its tangent: the offset is then measured square to the tangent).
[[nodiscard]] RoutePoint nearest_on_route(const map::Map& m, const ProgressState& s,
                                          const map::EnuPoint& p);

}  // namespace fsae::control::trajectory
