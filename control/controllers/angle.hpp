#pragma once
// Angles in control/: compass convention (0 = north, clockwise positive, radians), as the GPS
// track and the original's bearings; a positive steering command turns right (clockwise).

#include <cmath>
#include <numbers>

#include "control/map/map_types.hpp"

namespace fsae::control {

// Into [-pi, pi): the short way round, so a bearing across north is never a 2 pi error.
[[nodiscard]] inline double wrap_pi(double a_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double r = std::fmod(a_rad + std::numbers::pi, kTwoPi);
  if (r < 0.0) r += kTwoPi;
  return r - std::numbers::pi;
}

// Compass bearing of an ENU direction: atan2(east, north).
[[nodiscard]] inline double bearing_of(double east, double north) {
  return std::atan2(east, north);
}

[[nodiscard]] inline double distance_m(const map::EnuPoint& a, const map::EnuPoint& b) {
  return std::hypot(a.east_m - b.east_m, a.north_m - b.north_m);
}

}  // namespace fsae::control
