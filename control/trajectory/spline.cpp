#include "control/trajectory/spline.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::control::trajectory {

namespace {

// Natural spline second derivatives by the tridiagonal (Thomas) solve.
void solve_natural(const std::array<double, kMaxKnots>& t, const std::array<double, kMaxKnots>& v,
                   std::size_t n, std::array<double, kMaxKnots>& m) {
  m.fill(0.0);
  if (n < 3) return;
  std::array<double, kMaxKnots> c{};
  std::array<double, kMaxKnots> d{};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1];
    const double h1 = t[i + 1] - t[i];
    const double a = h0;
    const double b = 2.0 * (h0 + h1);
    const double cc = h1;
    const double rhs = 6.0 * ((v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0);
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (rhs - a * d[i - 1]) / denom;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = d[i] - c[i] * m[i + 1];
    if (i == 1) break;
  }
}

}  // namespace

void PseudoTimeSpline::fit(const map::EnuPoint* knots, std::size_t count, double speed_mps) {
  n_ = 0;
  const double v = speed_mps > 1e-3 ? speed_mps : 1e-3;
  for (std::size_t i = 0; i < count && n_ < kMaxKnots; ++i) {
    if (n_ > 0) {
      const double chord = std::hypot(knots[i].east_m - x_[n_ - 1], knots[i].north_m - y_[n_ - 1]);
      if (chord < 1e-3) continue;
      t_[n_] = t_[n_ - 1] + chord / v;
    } else {
      t_[0] = 0.0;
    }
    x_[n_] = knots[i].east_m;
    y_[n_] = knots[i].north_m;
    ++n_;
  }
  solve_natural(t_, x_, n_, mx_);
  solve_natural(t_, y_, n_, my_);
}

std::size_t PseudoTimeSpline::segment(double t_s) const {
  std::size_t i = 0;
  while (i + 2 < n_ && t_s > t_[i + 1]) ++i;
  return i;
}

// On [t_i, t_i+1] with h = t_i+1 - t_i, a = (t_i+1 - t)/h, b = (t - t_i)/h:
// s(t) = a v_i + b v_i+1 + ((a^3 - a) m_i + (b^3 - b) m_i+1) h^2 / 6.
map::EnuPoint PseudoTimeSpline::position(double t_s) const {
  if (!valid()) return {};
  const std::size_t i = segment(t_s);
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t_s) / h;
  const double b = (t_s - t_[i]) / h;
  auto eval = [&](const auto& v, const auto& m) {
    return a * v[i] + b * v[i + 1] +
           ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0;
  };
  return {eval(x_, mx_), eval(y_, my_)};
}

map::EnuPoint PseudoTimeSpline::velocity(double t_s) const {
  if (!valid()) return {};
  const std::size_t i = segment(t_s);
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t_s) / h;
  const double b = (t_s - t_[i]) / h;
  auto eval = [&](const auto& v, const auto& m) {
    return (v[i + 1] - v[i]) / h +
           (-(3.0 * a * a - 1.0) * m[i] + (3.0 * b * b - 1.0) * m[i + 1]) * h / 6.0;
  };
  return {eval(x_, mx_), eval(y_, my_)};
}

map::EnuPoint PseudoTimeSpline::acceleration(double t_s) const {
  if (!valid()) return {};
  const std::size_t i = segment(t_s);
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t_s) / h;
  const double b = (t_s - t_[i]) / h;
  return {a * mx_[i] + b * mx_[i + 1], a * my_[i] + b * my_[i + 1]};
}

double PseudoTimeSpline::curvature_1pm(double t_s) const {
  const map::EnuPoint v = velocity(t_s);
  const map::EnuPoint a = acceleration(t_s);
  const double speed = std::hypot(v.east_m, v.north_m);
  if (speed < 1e-9) return 0.0;
  // Clockwise positive in the (east, north) plane: minus the usual counter-clockwise cross.
  return -(v.east_m * a.north_m - v.north_m * a.east_m) / (speed * speed * speed);
}

}  // namespace fsae::control::trajectory
