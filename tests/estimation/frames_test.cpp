// The map frame (GeographicLib LocalCartesian) and the original's flat projection, importer only.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "estimation/frames/geo_frame.hpp"
#include "estimation/frames/legacy_projection.hpp"

namespace fsae::estimation {
namespace {

const Geodetic kUwa{-31.980569, 115.817807, 0};  // the original's default datum

TEST(GeoFrame, DatumIsTheOriginAndTheInverseIsExact) {
  const GeoFrame frame(kUwa);
  const Enu origin = frame.to_enu(kUwa);
  EXPECT_NEAR(origin.east_m, 0, 1e-9);
  EXPECT_NEAR(origin.north_m, 0, 1e-9);
  for (const Enu e : {Enu{100, 0, 0}, Enu{0, -250, 0}, Enu{-1234.5, 987.25, 3}}) {
    const Enu back = frame.to_enu(frame.to_geodetic(e));
    EXPECT_NEAR(back.east_m, e.east_m, 1e-6);
    EXPECT_NEAR(back.north_m, e.north_m, 1e-6);
    EXPECT_NEAR(back.up_m, e.up_m, 1e-6);
  }
}

TEST(GeoFrame, ScaleMatchesTheEllipsoidAtUwa) {
  const GeoFrame frame(kUwa);
  // WGS-84 (a = 6378137 m, f = 1/298.257223563) at 31.98 S: the meridian radius
  // M = a(1 - e^2)/(1 - e^2 sin^2 phi)^1.5 gives 110.886 m per 0.001 deg of latitude, the prime
  // vertical N = a/sqrt(1 - e^2 sin^2 phi) gives N cos(phi) = 94.513 m per 0.001 deg of longitude.
  const Enu north = frame.to_enu({kUwa.lat_deg + 0.001, kUwa.lon_deg, 0});
  const Enu east = frame.to_enu({kUwa.lat_deg, kUwa.lon_deg + 0.001, 0});
  EXPECT_NEAR(north.north_m, 110.886, 0.005);
  EXPECT_NEAR(east.east_m, 94.513, 0.005);
}

TEST(GeoFrame, BadDatumIsRejectedNamingTheValue) {
  EXPECT_THROW(GeoFrame({91, 0, 0}), std::invalid_argument);
  EXPECT_THROW(GeoFrame({0, 180.5, 0}), std::invalid_argument);
  EXPECT_THROW(GeoFrame({std::nan(""), 0, 0}), std::invalid_argument);
  try {
    check_geodetic({-95, 0, 0}, "datum");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("datum: latitude -95"), std::string::npos) << e.what();
  }
}

TEST(LegacyProjection, ReproducesTheOriginalFormulaBugIncluded) {
  // 100 m north of the datum: y = R 2 pi dlat / 360 with R = 6,371,000 m.
  const double dlat = 100.0 / (6'371'000.0 * 2 * M_PI / 360.0);
  const LegacyXy xy = legacy_to_xy({kUwa.lat_deg + dlat, kUwa.lon_deg + 0.001, 0}, kUwa);
  EXPECT_NEAR(xy.y_m, 100.0, 1e-9);
  // East: cos() of the latitude's degree value taken as radians, as the original did.
  const double factor = std::cos(std::fabs(kUwa.lat_deg + dlat));
  EXPECT_NEAR(factor, 0.8448, 0.0005);
  EXPECT_NEAR(xy.x_m, 6'371'000.0 * factor * 2 * M_PI / 360.0 * 0.001, 1e-9);
}

TEST(LegacyProjection, ImportInvertsTheSameFormula) {
  for (const LegacyXy xy : {LegacyXy{0, 0}, LegacyXy{55.5, -120.25}, LegacyXy{-300, 410}}) {
    const Geodetic g = legacy_to_geodetic(xy, kUwa);
    const LegacyXy back = legacy_to_xy(g, kUwa);
    EXPECT_NEAR(back.x_m, xy.x_m, 1e-6);
    EXPECT_NEAR(back.y_m, xy.y_m, 1e-6);
  }
  // Where the original's factor is zero (cos(x rad) = 0 at |lat| = pi/2 "degrees") nothing
  // can be recovered.
  EXPECT_THROW((void)legacy_to_geodetic({10, 0}, {M_PI / 2, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace fsae::estimation
