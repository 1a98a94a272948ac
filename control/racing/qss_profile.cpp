#include "control/racing/qss_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace fsae::control::racing {
namespace {

// Lateral acceleration a circle of grip allows (fraction * mu * g).
double grip_accel_mps2(const CarLimits& car, double grip_fraction) {
  return grip_fraction * car.friction_coefficient * kGravityMps2;
}

// One segment of the forward pass: from speed v0 at curvature k0 over ds to a point of
// curvature k1 and speed cap cap1. The drive force is the lesser of the motors and the circle
// at the near end, then the circle at the far end (at the speed reached) if that leaves less.
double accelerate(const CarLimits& car, double fraction, double v0, double k0, double k1,
                  double cap1, double ds) {
  const auto reach = [&](double force_n) {
    const double a = (force_n - resistance_force_n(car, v0)) / car.mass_kg;
    return std::min(cap1, std::sqrt(std::max(0.0, v0 * v0 + 2.0 * a * ds)));
  };
  double force_n = std::min(drive_force_n(car, v0), tyre_long_force_left_n(car, fraction, v0, k0));
  const double v1 = reach(force_n);
  const double far_n = tyre_long_force_left_n(car, fraction, v1, k1);
  // A smaller force reaches a lower speed, where the far end's circle leaves more: still inside.
  if (far_n < force_n) force_n = far_n;
  return reach(force_n);
}

// One segment of the backward pass: the most speed v0 at curvature k0 (cap cap0) from which the
// car can brake to v1 at curvature k1 over ds.
double brake_back(const CarLimits& car, double fraction, double v1, double k1, double k0,
                  double cap0, double ds) {
  const auto reach = [&](double force_n) {
    const double d = (force_n + resistance_force_n(car, v1)) / car.mass_kg;
    return std::min(cap0, std::sqrt(v1 * v1 + 2.0 * d * ds));
  };
  double force_n = std::min(car.brake_force_max_n, tyre_long_force_left_n(car, fraction, v1, k1));
  const double v0 = reach(force_n);
  const double near_n = tyre_long_force_left_n(car, fraction, v0, k0);
  if (near_n < force_n) force_n = near_n;
  return reach(force_n);
}

void check_inputs(std::span<const double> kappa, std::span<const double> ds, const CarLimits& car,
                  const ProfileOptions& o) {
  const std::size_t n = kappa.size();
  if (n < 2) throw std::invalid_argument("speed profile: a line needs at least 2 points");
  const std::size_t segments = o.closed ? n : n - 1;
  if (ds.size() != segments) {
    throw std::invalid_argument("speed profile: " + std::to_string(ds.size()) +
                                " segment lengths for " + std::to_string(n) + " points on " +
                                (o.closed ? "a closed" : "an open") + " line (expected " +
                                std::to_string(segments) + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(kappa[i])) {
      throw std::invalid_argument("speed profile: curvature at point " + std::to_string(i) +
                                  " is not finite");
    }
  }
  for (std::size_t i = 0; i < segments; ++i) {
    if (!(std::isfinite(ds[i]) && ds[i] > 0)) {
      throw std::invalid_argument("speed profile: segment " + std::to_string(i) + " length " +
                                  std::to_string(ds[i]) + " m must be positive");
    }
  }
  if (!(o.grip_fraction > 0 && o.grip_fraction <= 1)) {
    throw std::invalid_argument("speed profile: grip_fraction " + std::to_string(o.grip_fraction) +
                                " is outside (0, 1]");
  }
  if (!(o.start_speed_mps >= 0) || std::isinf(o.start_speed_mps) || !(o.end_speed_mps >= 0)) {
    throw std::invalid_argument("speed profile: start and end speeds must be >= 0 (start finite)");
  }
  check_car_limits(car);
}

}  // namespace

double tyre_long_force_left_n(const CarLimits& car, double fraction, double speed_mps,
                              double curvature_1pm) noexcept {
  const double limit = grip_accel_mps2(car, fraction);
  const double lat_share = speed_mps * speed_mps * std::abs(curvature_1pm) / limit;
  return car.mass_kg * limit * std::sqrt(std::max(0.0, 1.0 - lat_share * lat_share));
}

void compute_qss_profile(std::span<const double> kappa, std::span<const double> ds,
                         const CarLimits& car, const ProfileOptions& o, SpeedProfile& out) {
  check_inputs(kappa, ds, car, o);
  const std::size_t n = kappa.size();
  const double f = o.grip_fraction;
  const double lat_limit = grip_accel_mps2(car, f);
  out = SpeedProfile{};
  auto& cap = out.limit_speed_mps;
  cap.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double k = std::abs(kappa[i]);
    cap[i] = k > 0 ? std::min(car.top_speed_mps, std::sqrt(lat_limit / k)) : car.top_speed_mps;
  }

  // Forward: a closed lap restarts from the speed the previous pass arrived back with; the start
  // speed only falls, and a lap that touches its grip limit anywhere repeats exactly.
  auto& v = out.speed_mps;
  v = cap;
  const auto forward_from = [&](double start) {
    v[0] = start;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      v[i + 1] = accelerate(car, f, v[i], kappa[i], kappa[i + 1], cap[i + 1], ds[i]);
    }
  };
  out.forward_passes = 1;
  if (o.closed) {
    double start = cap[0];
    out.converged = false;
    for (; out.forward_passes <= o.max_lap_passes; ++out.forward_passes) {
      forward_from(start);
      const double back = accelerate(car, f, v[n - 1], kappa[n - 1], kappa[0], cap[0], ds[n - 1]);
      if (std::abs(back - start) <= o.converge_tol_mps) {
        out.converged = true;
        break;
      }
      start = back;
    }
    out.forward_passes = std::min(out.forward_passes, o.max_lap_passes);
  } else {
    forward_from(std::min(o.start_speed_mps, cap[0]));
  }

  // Backward, on the forward result: never raises a speed.
  const std::vector<double> reached = v;
  const auto backward_from = [&](double end) {
    v[n - 1] = std::min(reached[n - 1], end);
    for (std::size_t i = n - 1; i-- > 0;) {
      v[i] =
          std::min(reached[i], brake_back(car, f, v[i + 1], kappa[i + 1], kappa[i], cap[i], ds[i]));
    }
  };
  out.backward_passes = 1;
  if (o.closed) {
    double end = reached[n - 1];
    bool converged = false;
    for (; out.backward_passes <= o.max_lap_passes; ++out.backward_passes) {
      backward_from(end);
      const double back = std::min(
          reached[n - 1], brake_back(car, f, v[0], kappa[0], kappa[n - 1], cap[n - 1], ds[n - 1]));
      if (std::abs(back - end) <= o.converge_tol_mps) {
        converged = true;
        break;
      }
      end = back;
    }
    out.backward_passes = std::min(out.backward_passes, o.max_lap_passes);
    out.converged = out.converged && converged;
  } else {
    backward_from(o.end_speed_mps);
  }

  // Figures: time, acceleration along and across the path.
  const std::size_t segments = o.closed ? n : n - 1;
  out.lat_accel_mps2.resize(n);
  out.long_accel_mps2.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    out.lat_accel_mps2[i] = v[i] * v[i] * kappa[i];
    out.peak_lat_accel_mps2 = std::max(out.peak_lat_accel_mps2, std::abs(out.lat_accel_mps2[i]));
  }
  for (std::size_t i = 0; i < segments; ++i) {
    const double v0 = v[i], v1 = v[(i + 1) % n];
    if (v0 + v1 <= 1e-9) {
      throw std::invalid_argument("speed profile: the car cannot move on segment " +
                                  std::to_string(i) + " (0 m/s at both ends)");
    }
    // Constant acceleration over the segment: time = ds / mean speed.
    out.lap_time_s += 2.0 * ds[i] / (v0 + v1);
    out.length_m += ds[i];
    const double a = (v1 * v1 - v0 * v0) / (2.0 * ds[i]);
    out.long_accel_mps2[i] = a;
    out.peak_accel_mps2 = std::max(out.peak_accel_mps2, a);
    out.peak_decel_mps2 = std::max(out.peak_decel_mps2, -a);
  }
}

}  // namespace fsae::control::racing
