#pragma once
// The original car's flat projection (Control::LatLongToXY / XYToLatLong, original-system.md
// §0.2), kept only to import maps it wrote: x and y in old .wyp files were made with it, so the
// importer must invert exactly the same formula, bug included. R = 6,371,000 m and
//   y = R·2π·(lat − lat0)/360,  x = R·cos(|lat|)·2π·(lon − lon0)/360
// with the latitude in DEGREES passed to cos() as if radians (at UWA cos(31.98 rad) = 0.845
// against cos(31.98°) = 0.848: 0.4 % off; elsewhere the east axis may even flip). Never use it
// for anything new: GeoFrame is the map frame.

#include "estimation/frames/geo_frame.hpp"

namespace fsae::estimation {

inline constexpr double kLegacyEarthRadiusM = 6'371'000.0;

struct LegacyXy {
  double x_m = 0;  // "east"
  double y_m = 0;  // "north"
};

[[nodiscard]] LegacyXy legacy_to_xy(const Geodetic& point, const Geodetic& datum) noexcept;

// The inverse. Throws std::invalid_argument when the factor cos(|lat|) is zero there, where
// the original wrote x = 0 for every longitude and nothing can be recovered.
[[nodiscard]] Geodetic legacy_to_geodetic(const LegacyXy& xy, const Geodetic& datum);

}  // namespace fsae::estimation
