#pragma once
// Lat/lon <-> local ENU metres at a map datum (GeographicLib LocalCartesian), and the original
// car's flat projection, kept only to import its old files. Host-side; kept small and local to
// control/map until the frames of estimation/ and control/ are unified.

#include <GeographicLib/LocalCartesian.hpp>
#include <optional>

#include "control/map/map_types.hpp"

namespace fsae::control::map {

// WGS-84 tangent plane at the datum; points are taken at the datum's altitude (a 2-D map).
class LocalFrame {
 public:
  explicit LocalFrame(const Datum& datum);
  [[nodiscard]] EnuPoint to_enu(const GeoPoint& p) const;
  [[nodiscard]] GeoPoint to_geo(const EnuPoint& p) const;

 private:
  GeographicLib::LocalCartesian frame_;
  double alt_m_;
};

// Finite, |lat| <= 90, |lon| <= 180.
[[nodiscard]] bool valid_geo(const GeoPoint& p);
[[nodiscard]] double range_m(const EnuPoint& p);

// The original's equirectangular projection (research/original-system.md §0.2): R = 6371 km and
// the latitude in degrees passed to cos() as if it were radians. Old `.wyp` x values were made
// with it, so only its exact inverse recovers their longitudes. Empty when the inverse is
// undefined (cos of the bogus angle near zero).
[[nodiscard]] std::optional<GeoPoint> legacy_xy_to_geo(const GeoPoint& datum, double x_m,
                                                       double y_m);
[[nodiscard]] EnuPoint legacy_geo_to_xy(const GeoPoint& datum, const GeoPoint& p);

}  // namespace fsae::control::map
