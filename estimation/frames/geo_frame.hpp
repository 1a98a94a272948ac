#pragma once
// The map frame: east-north-up metres about a datum, through GeographicLib's LocalCartesian
// (exact on the WGS-84 ellipsoid, with an exact inverse), as robot_localization does with
// use_local_cartesian (research/estimation-control.md §1.1), which also avoids UTM-zone trouble.
// The original car's flat projection lives in legacy_projection.hpp, for importing old maps only.

#include <GeographicLib/LocalCartesian.hpp>

namespace fsae::estimation {

struct Geodetic {
  double lat_deg = 0;
  double lon_deg = 0;
  double alt_m = 0;  // above the WGS-84 ellipsoid
};

struct Enu {
  double east_m = 0;
  double north_m = 0;
  double up_m = 0;
};

// Throws std::invalid_argument naming the value when a latitude or longitude is not finite or
// out of range (|lat| <= 90, |lon| <= 180).
void check_geodetic(const Geodetic& g, const char* what);

class GeoFrame {
 public:
  explicit GeoFrame(const Geodetic& datum);  // throws as check_geodetic

  [[nodiscard]] Enu to_enu(const Geodetic& g) const noexcept;
  [[nodiscard]] Geodetic to_geodetic(const Enu& e) const noexcept;
  [[nodiscard]] const Geodetic& datum() const noexcept { return datum_; }

 private:
  Geodetic datum_;
  GeographicLib::LocalCartesian frame_;
};

}  // namespace fsae::estimation
