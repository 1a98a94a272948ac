#pragma once
// What the controllers follow, recomputed at every position update (paper §5): a pseudo-time
// spline from the car through the next few waypoints, the bearing along it a short look-ahead
// from the car, and the car's offset from the straight segment it is on (for Stanley).

#include <cstddef>

#include "control/map/map_types.hpp"
#include "control/trajectory/progress.hpp"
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
  // The segment from the previous waypoint (or start) to the next one.
  double segment_heading_rad = 0.0;  // compass
  // Of the point given as `axle`: positive = left of the segment (so steer right to correct).
  double cross_track_m = 0.0;
};

// `axle` is the point whose offset Stanley needs (the front axle); pass the car position for
// the plain offset.
[[nodiscard]] Reference compute_reference(const map::Map& m, const ReferenceConfig& c,
                                          const ProgressState& s, const map::EnuPoint& car,
                                          const map::EnuPoint& axle, PseudoTimeSpline& scratch);

}  // namespace fsae::control::trajectory
