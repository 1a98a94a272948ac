#pragma once
// A parametric natural cubic spline x(t), y(t) through a few knots, over the paper's
// "pseudo-time" (§5): constant speed between knots, so t advances with chord length. Fixed
// capacity, no allocation: it is rebuilt at every position update inside the loop.

#include <array>
#include <cstddef>

#include "control/map/map_types.hpp"

namespace fsae::control::trajectory {

inline constexpr std::size_t kMaxKnots = 8;

class PseudoTimeSpline {
 public:
  // Knots closer than 1 mm to the previous one are skipped (they would make a zero interval).
  // speed_mps only scales pseudo-time; the geometry does not depend on it. Needs >= 2 knots
  // left after skipping, else valid() is false.
  void fit(const map::EnuPoint* knots, std::size_t count, double speed_mps);

  [[nodiscard]] bool valid() const { return n_ >= 2; }
  [[nodiscard]] double end_time_s() const { return valid() ? t_[n_ - 1] : 0.0; }
  [[nodiscard]] map::EnuPoint position(double t_s) const;
  // dx/dt, dy/dt in m/s of pseudo-time.
  [[nodiscard]] map::EnuPoint velocity(double t_s) const;
  [[nodiscard]] map::EnuPoint acceleration(double t_s) const;
  // Signed curvature (1/m, positive = turning right/clockwise).
  [[nodiscard]] double curvature_1pm(double t_s) const;

 private:
  [[nodiscard]] std::size_t segment(double t_s) const;

  std::size_t n_ = 0;
  std::array<double, kMaxKnots> t_{};
  std::array<double, kMaxKnots> x_{};
  std::array<double, kMaxKnots> y_{};
  // Second derivatives at the knots (natural: zero at both ends).
  std::array<double, kMaxKnots> mx_{};
  std::array<double, kMaxKnots> my_{};
};

}  // namespace fsae::control::trajectory
