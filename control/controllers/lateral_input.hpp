#pragma once
// What every path-following lateral controller (Stanley, LQR) reads in a step: the path at the
// controller's own point and the car's motion. control_step fills it once per controller
// (lateral_input there); each controller's extras sit beside it (LqrInput's feed-forward).
//
// Compass convention throughout: headings clockwise from north, curvature and yaw rate positive
// turning right, cross-track positive when the controller's point (Stanley: the front axle,
// LQR: the centre of mass) is left of the path.

#include <cmath>

namespace fsae::control::controllers {

struct LateralInput {
  double path_heading_rad = 0.0;
  double path_curvature_1pm = 0.0;
  double heading_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double cross_track_m = 0.0;
  double speed_mps = 0.0;
};

// A step with any non-finite field holds its last output (both controllers' rule).
[[nodiscard]] inline bool all_finite(const LateralInput& in) noexcept {
  return std::isfinite(in.path_heading_rad) && std::isfinite(in.path_curvature_1pm) &&
         std::isfinite(in.heading_rad) && std::isfinite(in.yaw_rate_radps) &&
         std::isfinite(in.cross_track_m) && std::isfinite(in.speed_mps);
}

}  // namespace fsae::control::controllers
