#include "control/map/geo.hpp"

#include <cmath>
#include <numbers>

namespace fsae::control::map {

namespace {
// The original's EARTH_RADIUS (Control.h), used only by the legacy projection.
constexpr double kLegacyEarthRadius_m = 6'371'000.0;
constexpr double kMetresPerDegree = kLegacyEarthRadius_m * 2.0 * std::numbers::pi / 360.0;
// Below this the bogus cosine makes the east axis degenerate (e.g. near |lat| = 33 or 45 deg).
constexpr double kMinLegacyCos = 1e-3;
}  // namespace

LocalFrame::LocalFrame(const Datum& datum)
    : frame_(datum.lat_deg, datum.lon_deg, datum.alt_m), alt_m_(datum.alt_m) {}

EnuPoint LocalFrame::to_enu(const GeoPoint& p) const {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  frame_.Forward(p.lat_deg, p.lon_deg, alt_m_, x, y, z);
  return {x, y};
}

GeoPoint LocalFrame::to_geo(const EnuPoint& p) const {
  double lat = 0.0;
  double lon = 0.0;
  double h = 0.0;
  // z = 0 puts the point on the tangent plane; the horizontal error this adds is d^3/R^2,
  // 2.5e-8 m at 1 km.
  frame_.Reverse(p.east_m, p.north_m, 0.0, lat, lon, h);
  return {lat, lon};
}

bool valid_geo(const GeoPoint& p) {
  return std::isfinite(p.lat_deg) && std::isfinite(p.lon_deg) && std::abs(p.lat_deg) <= 90.0 &&
         std::abs(p.lon_deg) <= 180.0;
}

double range_m(const EnuPoint& p) {
  return std::hypot(p.east_m, p.north_m);
}

std::optional<GeoPoint> legacy_xy_to_geo(const GeoPoint& datum, double x_m, double y_m) {
  const double lat = y_m / kMetresPerDegree + datum.lat_deg;
  // Control::XYToLatLong: the cosine of the point's own latitude, degrees read as radians.
  const double c = std::cos(std::abs(lat));
  if (std::abs(c) < kMinLegacyCos) return std::nullopt;
  return GeoPoint{lat, x_m / (kMetresPerDegree * c) + datum.lon_deg};
}

EnuPoint legacy_geo_to_xy(const GeoPoint& datum, const GeoPoint& p) {
  return {kMetresPerDegree * std::cos(std::abs(p.lat_deg)) * (p.lon_deg - datum.lon_deg),
          kMetresPerDegree * (p.lat_deg - datum.lat_deg)};
}

}  // namespace fsae::control::map
