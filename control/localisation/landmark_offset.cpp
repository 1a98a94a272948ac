#include "control/localisation/landmark_offset.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::control::localisation {

std::size_t landmark_offset_update(const LandmarkOffsetConfig& c, LandmarkOffsetState& s,
                                   std::span<const map::EnuPoint> landmarks,
                                   std::span<const map::EnuPoint> seen, double gps_sigma_m,
                                   std::int64_t now_ns) {
  if (!std::isfinite(gps_sigma_m) || gps_sigma_m < 0.0) return 0;
  // Predict: the offset's variance grows towards that of the difference of two GPS errors.
  const double limit_m2 = 2.0 * gps_sigma_m * gps_sigma_m;
  const double dt_s = s.last_ns < 0 ? 0.0 : static_cast<double>(now_ns - s.last_ns) * 1e-9;
  s.variance_m2 =
      s.last_ns < 0
          ? limit_m2
          : std::min(limit_m2, s.variance_m2 + limit_m2 * std::max(0.0, dt_s) / c.drift_time_s);
  s.last_ns = now_ns;

  double sum_e = 0, sum_n = 0;
  std::size_t matched = 0;
  for (const map::EnuPoint& p : seen) {
    const double pe = p.east_m + s.offset.east_m, pn = p.north_m + s.offset.north_m;
    double best = c.gate_m * c.gate_m;
    const map::EnuPoint* match = nullptr;
    for (const map::EnuPoint& l : landmarks) {
      const double d2 = (l.east_m - pe) * (l.east_m - pe) + (l.north_m - pn) * (l.north_m - pn);
      if (d2 < best) best = d2, match = &l;
    }
    if (match == nullptr) {
      ++s.unmatched;
      continue;
    }
    sum_e += match->east_m - p.east_m;
    sum_n += match->north_m - p.north_m;
    ++matched;
  }
  if (matched == 0) return 0;
  const double n = static_cast<double>(matched);
  const double me = sum_e / n, mn = sum_n / n;
  if (std::hypot(me, mn) > c.max_offset_m) {
    ++s.refused;
    return 0;
  }
  s.matched += matched;
  const double r_m2 = c.sighting_sigma_m * c.sighting_sigma_m / n;
  const double k = s.variance_m2 + r_m2 > 0.0 ? s.variance_m2 / (s.variance_m2 + r_m2) : 0.0;
  s.offset.east_m += k * (me - s.offset.east_m);
  s.offset.north_m += k * (mn - s.offset.north_m);
  s.variance_m2 *= 1.0 - k;
  // Sighting errors repeat from scan to scan (a heading error places every cone alike), so
  // the filter would walk slowly to them; no drift beyond three sigma of the difference of two
  // GPS errors is believed.
  const double bound_m = 3.0 * std::sqrt(limit_m2);
  s.offset.east_m = std::clamp(s.offset.east_m, -bound_m, bound_m);
  s.offset.north_m = std::clamp(s.offset.north_m, -bound_m, bound_m);
  return matched;
}

}  // namespace fsae::control::localisation
