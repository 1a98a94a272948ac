#pragma once
// A cone-marked track's cones (the scenario's [track.cones]): a line of cones along each edge,
// one every spacing_m of centre line, each outside_m beyond the edge, as a driverless event
// marks its track. Listing them one by one would take hundreds of [[obstacle]] tables that
// drift out of step with the track when a point moves; placed from the track, they cannot.
// A cone that would land on the road (the inside of a corner sharper than the polyline's
// sampling lets the offset reach another segment's road) or within half a spacing of a cone
// already placed (where an inside edge bunches up) is left out.

#include <vector>

#include "sim/scenario/scenario.hpp"

namespace fsae::sim {

struct ConeLines {
  double spacing_m = 0;    // 0: no cones
  double outside_m = 0.3;  // the cone's centre beyond the edge
  double base_m = 0.23;    // a small cone's base, square in the model
  double height_m = 0.33;
};

// Both edges' cones, left edge first, each from the start of the centre line.
[[nodiscard]] std::vector<Obstacle> cone_lines(const Track& track, const ConeLines& cones);

}  // namespace fsae::sim
