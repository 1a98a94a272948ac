#pragma once
// What the controllers follow, recomputed at every position update (paper §5): a pseudo-time
// spline from the car through the next few waypoints, the bearing along it a short look-ahead
// from the car; and, for Stanley, the nearest point of the route's own curve (route_curve.hpp)
// to the front axle: its heading, curvature and the axle's offset from it.

#include <cstddef>

#include "control/map/map_types.hpp"
#include "control/trajectory/progress.hpp"
#include "control/trajectory/route_curve.hpp"
#include "control/trajectory/spline.hpp"

namespace fsae::control::trajectory {

struct ReferenceConfig {
  // Waypoints ahead of the car the spline passes through (the original used 3).
  int spline_waypoints;
  // Where along the spline the bearing is taken: the original's 0.1 m made the bearing follow
  // each wiggle of the spline at the car; a little more smooths it without cutting corners.
  double lookahead_m;
};

struct Reference {
  bool valid = false;
  double bearing_rad = 0.0;  // compass
  // Signed curvature of the spline at the look-ahead (1/m, positive = right).
  double curvature_1pm = 0.0;
  double distance_to_next_m = 0.0;
  // The route's curve at the point nearest to `axle`.
  double path_heading_rad = 0.0;    // compass
  double path_curvature_1pm = 0.0;  // positive = right
  // Of the point given as `axle`: positive = left of the route (so steer right to correct).
  double cross_track_m = 0.0;
};

// `axle` is the point whose offset Stanley needs (the front axle); pass the car position for
// the plain offset.
[[nodiscard]] Reference compute_reference(const map::Map& m, const ReferenceConfig& c,
                                          const ProgressState& s, const map::EnuPoint& car,
                                          const map::EnuPoint& axle, PseudoTimeSpline& scratch);

}  // namespace fsae::control::trajectory
