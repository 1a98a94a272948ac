#pragma once
// The open-loop check of the bound: a simple tracking law that drives the simulator's
// VehicleModel along the bound's line at the bound's speeds with perfect state. Steering is
// the line's curvature ahead (the actuator's lag ahead) through the kinematic bicycle plus the
// linear-tyre understeer term, with a small correction on the lateral and heading error;
// throttle and brake are the force the profile's acceleration asks for (drag and rolling
// resistance added back) plus a small speed correction. Test code: not a controller for the
// car (that is issue 17's item 4).

#include <cstddef>

#include "control/racing/lap_bound.hpp"
#include "sim/scenario/track.hpp"
#include "sim/vehicle/vehicle_model.hpp"

namespace fsae::control::racing::test {

struct LineDrive {
  double lap_time_s = 0;              // simulated, from the start line back to it
  double bound_s = 0;                 // the profile's lap time
  double max_off_line_m = 0;          // centre of mass from the line
  double min_edge_clearance_m = 1e9;  // car side to the road edge (sim::Track), < 0: off it
  double peak_lat_g = 0;              // the model's body-frame acceleration
  double peak_long_g = 0;
  bool completed = false;  // the lap closed before the time limit
};

// Drives one flying lap of a closed line (or the open line from rest to its end).
[[nodiscard]] LineDrive drive_bound(const LapBound& bound, const sim::VehicleParams& vehicle,
                                    const sim::Track& track, double car_width_m);

}  // namespace fsae::control::racing::test
