#pragma once
// /api/maps/preview: what the car would make of a map, from the car's own code: the speed
// profile (control::prepare_map), the curve the controller follows through the waypoints
// (trajectory::nearest_on_route, sampled along each segment), and the places the car cannot
// drive: a curve tighter than its least turning radius. Pure; allocates the answer.

#include <nlohmann/json.hpp>

#include "control/control_params.hpp"

namespace fsae::op {

struct PreviewConfig {
  control::trajectory::SpeedConfig speed;  // [control.speed]
  double max_curvature_1pm;                // tan(max steer angle) / wheelbase
  int samples_per_segment;                 // points of the curve between two waypoints
};

[[nodiscard]] PreviewConfig preview_config(const control::ControlParams& p);

// {"errors", "spline", "infeasible", "lap_s"} of operator/API.md.
[[nodiscard]] nlohmann::ordered_json preview_map(const msg::Map& m, const PreviewConfig& c);

}  // namespace fsae::op
