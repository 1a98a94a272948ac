#pragma once
// The original car's flat projection (Control::LatLongToXY / XYToLatLong, original-system.md
// §0.2), kept only to import maps it wrote: x and y in old .wyp files were made with it, so the
// importer must invert exactly the same formula, bug included. R = 6,371,000 m and
//   y = R·2π·(lat − lat0)/360,  x = R·cos(|lat|)·2π·(lon − lon0)/360
// with the latitude in DEGREES passed to cos() as if radians (at UWA cos(31.98 rad) = 0.845
// against cos(31.98°) = 0.848: 0.4 % off; elsewhere the east axis may even flip). Never use it
// for anything new: GeoFrame is the map frame.

#include <optional>

#include "estimation/frames/geo_frame.hpp"

namespace fsae::estimation {

inline constexpr double kLegacyEarthRadiusM = 6'371'000.0;

struct LegacyXy {
  double x_m = 0;  // "east"
  double y_m = 0;  // "north"
};

[[nodiscard]] LegacyXy legacy_to_xy(const Geodetic& point, const Geodetic& datum) noexcept;

// The inverse; empty where the factor |cos(|lat|)| is below kLegacyMinCos: near its zeros
// (|lat| near 33, 45 or 58 "degrees") the original wrote almost the same x for every longitude,
// and dividing by it would turn centimetres of rounding into kilometres.
inline constexpr double kLegacyMinCos = 1e-3;
[[nodiscard]] std::optional<Geodetic> try_legacy_to_geodetic(const LegacyXy& xy,
                                                             const Geodetic& datum) noexcept;
// The same, throwing std::invalid_argument naming the latitude where it is empty.
[[nodiscard]] Geodetic legacy_to_geodetic(const LegacyXy& xy, const Geodetic& datum);

}  // namespace fsae::estimation
