#include "estimation/frames/legacy_projection.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fsae::estimation {
namespace {

constexpr double kMetresPerDegree = kLegacyEarthRadiusM * 2.0 * std::numbers::pi / 360.0;

// The original's east scale: the latitude's degree value fed to cos() as radians.
double legacy_east_factor(double lat_deg) noexcept {
  return std::cos(std::fabs(lat_deg));
}

}  // namespace

LegacyXy legacy_to_xy(const Geodetic& point, const Geodetic& datum) noexcept {
  return {kMetresPerDegree * legacy_east_factor(point.lat_deg) * (point.lon_deg - datum.lon_deg),
          kMetresPerDegree * (point.lat_deg - datum.lat_deg)};
}

std::optional<Geodetic> try_legacy_to_geodetic(const LegacyXy& xy, const Geodetic& datum) noexcept {
  Geodetic g;
  g.lat_deg = xy.y_m / kMetresPerDegree + datum.lat_deg;
  const double factor = legacy_east_factor(g.lat_deg);
  if (!(std::fabs(factor) >= kLegacyMinCos)) return std::nullopt;
  g.lon_deg = xy.x_m / (kMetresPerDegree * factor) + datum.lon_deg;
  g.alt_m = datum.alt_m;
  return g;
}

Geodetic legacy_to_geodetic(const LegacyXy& xy, const Geodetic& datum) {
  const std::optional<Geodetic> g = try_legacy_to_geodetic(xy, datum);
  if (!g) {
    throw std::invalid_argument("legacy map point at latitude " +
                                std::to_string(xy.y_m / kMetresPerDegree + datum.lat_deg) +
                                " deg: the original projection collapsed east to 0 there");
  }
  return *g;
}

}  // namespace fsae::estimation
