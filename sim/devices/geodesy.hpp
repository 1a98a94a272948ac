#pragma once
// Local ENU <-> WGS-84 for a scenario's datum (GeographicLib's exact LocalCartesian, so the
// emulators add only the error they are told to add).

#include <GeographicLib/LocalCartesian.hpp>

namespace fsae::sim {

struct Geodetic {
  double lat_deg = 0;
  double lon_deg = 0;
  double alt_m = 0;  // above the ellipsoid
};

class Datum {
 public:
  Datum(double lat_deg, double lon_deg, double alt_m = 0) : frame_(lat_deg, lon_deg, alt_m) {}

  [[nodiscard]] Geodetic to_geodetic(double east_m, double north_m, double up_m = 0) const {
    Geodetic g;
    frame_.Reverse(east_m, north_m, up_m, g.lat_deg, g.lon_deg, g.alt_m);
    return g;
  }
  void to_enu(const Geodetic& g, double& east_m, double& north_m, double& up_m) const {
    frame_.Forward(g.lat_deg, g.lon_deg, g.alt_m, east_m, north_m, up_m);
  }
  [[nodiscard]] double lat_deg() const { return frame_.LatitudeOrigin(); }
  [[nodiscard]] double lon_deg() const { return frame_.LongitudeOrigin(); }

 private:
  GeographicLib::LocalCartesian frame_;
};

}  // namespace fsae::sim
