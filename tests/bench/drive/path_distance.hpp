#pragma once
// Distance from a point to a polyline (open or closed), for the drive benchmark's cross-track
// figures: against the true path the car drove while the map was recorded (the path the map
// stands for), and against the map's own waypoint chords.

#include <span>

#include "control/map/map_types.hpp"

namespace fsae::bench {

[[nodiscard]] double distance_to_polyline(std::span<const control::map::EnuPoint> path, bool closed,
                                          const control::map::EnuPoint& p);

}  // namespace fsae::bench
