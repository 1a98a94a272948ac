#pragma once
// The map's types over estimation/frames, which holds the one implementation of the map frame
// (GeographicLib LocalCartesian) and of the original car's flat projection (for importing its
// old files only).

#include <optional>

#include "control/map/map_types.hpp"
#include "estimation/frames/geo_frame.hpp"

namespace fsae::control::map {

// WGS-84 tangent plane at the datum; points are taken at the datum's altitude (a 2-D map).
// Throws std::invalid_argument for a datum out of range.
class LocalFrame {
 public:
  explicit LocalFrame(const Datum& datum);
  [[nodiscard]] EnuPoint to_enu(const GeoPoint& p) const;
  [[nodiscard]] GeoPoint to_geo(const EnuPoint& p) const;

 private:
  estimation::GeoFrame frame_;
};

// Finite, |lat| <= 90, |lon| <= 180.
[[nodiscard]] bool valid_geo(const GeoPoint& p);
[[nodiscard]] double range_m(const EnuPoint& p);

// The original's equirectangular projection (estimation/frames/legacy_projection.hpp). Empty
// when its inverse is undefined (cos of the bogus angle near zero).
[[nodiscard]] std::optional<GeoPoint> legacy_xy_to_geo(const GeoPoint& datum, double x_m,
                                                       double y_m);
[[nodiscard]] EnuPoint legacy_geo_to_xy(const GeoPoint& datum, const GeoPoint& p);

}  // namespace fsae::control::map
