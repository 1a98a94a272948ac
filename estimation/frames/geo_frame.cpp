#include "estimation/frames/geo_frame.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fsae::estimation {

void check_geodetic(const Geodetic& g, const char* what) {
  if (!std::isfinite(g.lat_deg) || std::fabs(g.lat_deg) > 90.0) {
    throw std::invalid_argument(std::string(what) + ": latitude " + std::to_string(g.lat_deg) +
                                " deg is outside -90..90");
  }
  if (!std::isfinite(g.lon_deg) || std::fabs(g.lon_deg) > 180.0) {
    throw std::invalid_argument(std::string(what) + ": longitude " + std::to_string(g.lon_deg) +
                                " deg is outside -180..180");
  }
  if (!std::isfinite(g.alt_m)) {
    throw std::invalid_argument(std::string(what) + ": altitude is not a number");
  }
}

GeoFrame::GeoFrame(const Geodetic& datum) : datum_(datum) {
  check_geodetic(datum, "datum");
  frame_.Reset(datum.lat_deg, datum.lon_deg, datum.alt_m);
}

Enu GeoFrame::to_enu(const Geodetic& g) const noexcept {
  Enu e;
  frame_.Forward(g.lat_deg, g.lon_deg, g.alt_m, e.east_m, e.north_m, e.up_m);
  return e;
}

Geodetic GeoFrame::to_geodetic(const Enu& e) const noexcept {
  Geodetic g;
  frame_.Reverse(e.east_m, e.north_m, e.up_m, g.lat_deg, g.lon_deg, g.alt_m);
  return g;
}

}  // namespace fsae::estimation
