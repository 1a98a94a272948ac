#include "control/map/geo.hpp"

#include <cmath>

#include "estimation/frames/legacy_projection.hpp"

namespace fsae::control::map {

LocalFrame::LocalFrame(const Datum& datum)
    : frame_(estimation::Geodetic{datum.lat_deg, datum.lon_deg, datum.alt_m}) {}

EnuPoint LocalFrame::to_enu(const GeoPoint& p) const {
  const estimation::Enu e = frame_.to_enu({p.lat_deg, p.lon_deg, frame_.datum().alt_m});
  return {e.east_m, e.north_m};
}

GeoPoint LocalFrame::to_geo(const EnuPoint& p) const {
  // z = 0 puts the point on the tangent plane; the horizontal error this adds is d^3/R^2,
  // 2.5e-8 m at 1 km.
  const estimation::Geodetic g = frame_.to_geodetic({p.east_m, p.north_m, 0.0});
  return {g.lat_deg, g.lon_deg};
}

bool valid_geo(const GeoPoint& p) {
  return std::isfinite(p.lat_deg) && std::isfinite(p.lon_deg) && std::abs(p.lat_deg) <= 90.0 &&
         std::abs(p.lon_deg) <= 180.0;
}

double range_m(const EnuPoint& p) {
  return std::hypot(p.east_m, p.north_m);
}

std::optional<GeoPoint> legacy_xy_to_geo(const GeoPoint& datum, double x_m, double y_m) {
  const auto g = estimation::try_legacy_to_geodetic({x_m, y_m}, {datum.lat_deg, datum.lon_deg, 0});
  if (!g) return std::nullopt;
  return GeoPoint{g->lat_deg, g->lon_deg};
}

EnuPoint legacy_geo_to_xy(const GeoPoint& datum, const GeoPoint& p) {
  const estimation::LegacyXy xy =
      estimation::legacy_to_xy({p.lat_deg, p.lon_deg, 0}, {datum.lat_deg, datum.lon_deg, 0});
  return {xy.x_m, xy.y_m};
}

}  // namespace fsae::control::map
