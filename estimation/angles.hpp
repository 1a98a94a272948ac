#pragma once
// Angles in radians. Headings are compass headings: clockwise from true north, as NMEA courses
// and the Xsens NED yaw are, so no quantity changes convention on its way through the filters.

#include <cmath>
#include <numbers>

namespace fsae::estimation {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

// Into (-pi, pi].
[[nodiscard]] inline double wrap_pi(double a_rad) noexcept {
  a_rad = std::remainder(a_rad, 2.0 * kPi);  // [-pi, pi]
  return a_rad <= -kPi ? a_rad + 2.0 * kPi : a_rad;
}

// Into [0, 2 pi), for display as a compass heading.
[[nodiscard]] inline double wrap_two_pi(double a_rad) noexcept {
  const double w = wrap_pi(a_rad);
  return w < 0 ? w + 2.0 * kPi : w;
}

// The signed shortest turn from `from_rad` to `to_rad`, in (-pi, pi]: 359 deg to 1 deg is +2 deg.
[[nodiscard]] inline double angle_diff(double to_rad, double from_rad) noexcept {
  return wrap_pi(to_rad - from_rad);
}

}  // namespace fsae::estimation
