#pragma once
// The bench's maps as a designed track's (issue 17 item 2): each recorded waypoint gets the
// distance to the scenario's road edges (sim/scenario/track.hpp's widths) as the car saw them
// from where it truly was when it recorded the waypoint, and the map its racing line
// (control/racing/map_line.hpp), as `fsae-map racing-line` or the operator's save would make it.
// Measured from the true position, not the waypoint's: a waypoint carries the recording's GPS
// bias, and so does the drive that follows it, so edges relative to the waypoint (what a lidar
// on the car finds) keep the bias out; absolute edges put it all into the edge clearance
// (fsae-bench-drive, paper loop, consumer GPS, 2026-12-21: -0.6 m instead of a positive margin).

#include <string>
#include <vector>

#include "car/adapt/sightings.hpp"
#include "control/map/map_types.hpp"
#include "control/racing/car_limits.hpp"
#include "control/racing/racing_params.hpp"
#include "sim/scenario/track.hpp"

namespace fsae::bench {

// Sets every waypoint's edges from `track` (whose ENU `frames` carries into the map's), seen
// from the point of `true_path` (map frame) nearest the waypoint (the waypoint itself when the
// path is empty). A point beyond an edge gets 1 mm on that side: the corridor then refuses the
// road as too narrow, by name.
void stamp_scenario_edges(const sim::Track& track, const car::adapt::MapFrames& frames,
                          const std::vector<control::map::EnuPoint>& true_path,
                          control::map::Map& m);

// stamp_scenario_edges, then the racing line; returns the line's error ("" when made).
[[nodiscard]] std::string add_racing_line(const sim::Track& track,
                                          const car::adapt::MapFrames& frames,
                                          const std::vector<control::map::EnuPoint>& true_path,
                                          const control::racing::CarLimits& car,
                                          const control::racing::RacingConfig& racing,
                                          control::map::Map& m);

}  // namespace fsae::bench
