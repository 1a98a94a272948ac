#pragma once
// The quasi-steady-state speed profile along a line: at every point the fastest speed a point
// mass with a friction circle can hold there and reach from the points before and after it.
//   1. v_max(s) = min(top speed, sqrt(a_y_max / |kappa|)), a_y_max = fraction * mu * g;
//   2. a forward pass: the tyre force left for driving inside the circle,
//      m * a_x_max * sqrt(1 - (a_y / a_y_max)^2), capped by the motors (torque, power), less
//      drag and rolling resistance;
//   3. a backward pass: braking inside the circle, capped by the brakes, with drag and rolling
//      resistance helping;
//   4. a closed line repeats each pass round the lap until the start speed converges.
// The circle is checked at both ends of every segment (a second, smaller force when the far
// end's curvature leaves less), so no point of the result leaves it.
//
// Pure and time-free; it resizes its output vectors (allocation is fine: it runs off the loop).
// This is issue 17's item 3 profile too: control can call it on a map's line (the waypoints'
// curvature and spacing) with a grip fraction lowered where localisation is poor, in place of
// control/trajectory/speed_profile's curvature-only rule.

#include <limits>
#include <span>
#include <vector>

#include "control/racing/car_limits.hpp"

namespace fsae::control::racing {

struct ProfileOptions {
  double grip_fraction = 1.0;  // (0, 1]: share of mu * g used, laterally and longitudinally
  bool closed = false;         // the last point joins the first
  // Open lines only: speed at the first point, and the most allowed at the last (infinity:
  // free, a flying finish; 0: stop there, as a map's end).
  double start_speed_mps = 0;
  double end_speed_mps = std::numeric_limits<double>::infinity();
  // Closed lines: passes round the lap until the start speed moves less than this.
  double converge_tol_mps = 1e-6;
  int max_lap_passes = 100;
};

struct SpeedProfile {
  std::vector<double> speed_mps;        // at each point
  std::vector<double> limit_speed_mps;  // step 1's v_max at each point
  std::vector<double> lat_accel_mps2;   // v^2 * kappa at each point, signed as kappa
  // Over the segment leaving each point, (v1^2 - v0^2) / (2 ds); an open line's last is 0.
  std::vector<double> long_accel_mps2;
  double lap_time_s = 0;
  double length_m = 0;
  double peak_lat_accel_mps2 = 0;
  double peak_accel_mps2 = 0;
  double peak_decel_mps2 = 0;  // positive
  int forward_passes = 0;      // closed lines: laps each pass took to converge (1 when open)
  int backward_passes = 0;
  bool converged = true;
};

// curvature_1pm: signed curvature at each point (>= 2 points). segment_m: length from point i to
// i + 1, one per point on a closed line (the last closes the lap), one fewer on an open line.
// Throws std::invalid_argument naming what is wrong: sizes, a non-finite or non-positive
// segment, a grip fraction outside (0, 1], a car check_car_limits() refuses, or a line the car
// cannot move along (both ends of a segment at 0 m/s).
void compute_qss_profile(std::span<const double> curvature_1pm, std::span<const double> segment_m,
                         const CarLimits& car, const ProfileOptions& options, SpeedProfile& out);

// The friction circle's tyre force left along the path at a speed and curvature.
[[nodiscard]] double tyre_long_force_left_n(const CarLimits& car, double grip_fraction,
                                            double speed_mps, double curvature_1pm) noexcept;

}  // namespace fsae::control::racing
