#pragma once
// [control.racing]: how the lap-time bound places its line and how much grip it uses,
// declared once in racing_params.cpp.

#include "config/params.hpp"

namespace fsae::control::racing {

struct RacingConfig {
  double car_width_m;    // overall, tyre to tyre
  double edge_margin_m;  // kept clear between the car's side and a road edge
  // More kept clear by the line a map stores for the car to follow (not by the bound): room for
  // the follower's tracking error, given up where the road is too narrow for it.
  double tracking_allowance_m;
  double spacing_m;      // between the resampled centre line's points
  double grip_fraction;  // share of mu * g the speed profile uses
  bool line_search;      // fastest of the curvature-length family, else minimum curvature only
};

const config::Section<RacingConfig>& racing_section();

}  // namespace fsae::control::racing
