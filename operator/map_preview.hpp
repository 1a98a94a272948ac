#pragma once
// /api/maps/preview: what the car would make of a map, from the car's own code: the speed
// profile (control::prepare_map), the curve the controller follows through the waypoints
// (trajectory::nearest_on_route, sampled along each segment), and the places the car cannot
// drive: a curve tighter than its least turning radius. A map with road edges gets its racing
// line (control/racing/map_line.hpp, as the save computes it), and the curve and profile are
// then the line's, as prepare_map drives it. Pure; allocates the answer.

#include <nlohmann/json.hpp>

#include "control/control_params.hpp"
#include "control/racing/map_line.hpp"

namespace fsae::op {

struct PreviewConfig {
  control::trajectory::SpeedConfig speed;  // [control.speed]
  double max_curvature_1pm;                // tan(max steer angle) / wheelbase
  int samples_per_segment;                 // points of the curve between two waypoints
  control::racing::CarLimits car;          // [vehicle.dynamics]: turning circle and grip
  control::racing::RacingConfig racing;    // [control.racing]: car width, margin, spacing
};

[[nodiscard]] PreviewConfig preview_config(const control::ControlParams& p,
                                           const control::racing::RacingConfig& racing);

// {"errors", "spline", "infeasible", "lap_s", "racing_line", "racing_line_lap_s"} of
// operator/API.md.
[[nodiscard]] nlohmann::ordered_json preview_map(const msg::Map& m, const PreviewConfig& c);

}  // namespace fsae::op
