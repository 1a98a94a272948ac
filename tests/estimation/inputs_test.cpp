// The drivers' messages into the filters' inputs: NMEA epochs into fixes (the QStarz capture),
// Xsens orientation in each local frame into a compass heading and FRD rates.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <vector>

#include "drivers/nmea/nmea_parser.hpp"
#include "estimation/angles.hpp"
#include "estimation/from_drivers/gps_fix_assembler.hpp"
#include "estimation/from_drivers/sensor_adapters.hpp"
#include "tests/support/shared_files.hpp"

namespace fsae::estimation {
namespace {

const std::string kCapture = fsae::test::shared_file("captures/qstarz-bt-q818.nmea");

TEST(GpsFixAssembler, EveryEpochOfTheQstarzCaptureBecomesOneFix) {
  if (kCapture.empty()) GTEST_SKIP() << "captures/qstarz-bt-q818.nmea not found";
  std::ifstream in(kCapture, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // The datum at the capture's first GGA: 34 01.9764 N, 117 44.8274 W, 234.7 m + -33.2 m.
  const GeoFrame frame({34.03294, -117.74712333, 201.5});
  GpsFixAssembler assembler(frame);
  drivers::nmea::Parser parser;
  std::vector<GpsInput> fixes;
  std::int64_t rx = 0;
  parser.feed({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
              [&](const auto& m) {
                using T = std::remove_cvref_t<decltype(m)>;
                std::optional<GpsInput> f;
                if constexpr (std::is_same_v<T, drivers::nmea::Gga>) {
                  T copy = m;
                  copy.rx_time_ns = ++rx;
                  f = assembler.on_gga(copy);
                } else if constexpr (std::is_same_v<T, drivers::nmea::Rmc>) {
                  T copy = m;
                  copy.rx_time_ns = ++rx;
                  f = assembler.on_rmc(copy);
                }
                if (f) fixes.push_back(*f);
              });
  ASSERT_EQ(fixes.size(), 10U);
  EXPECT_NEAR(fixes[0].east_m, 0, 0.01);
  EXPECT_NEAR(fixes[0].north_m, 0, 0.01);
  for (const GpsInput& f : fixes) {
    EXPECT_EQ(f.fix_quality, 2);  // DGPS, as every GGA of the capture says
    EXPECT_EQ(f.num_sats, 10);
    EXPECT_LT(std::hypot(f.east_m, f.north_m), 50.0);
    ASSERT_TRUE(f.course_rad.has_value());  // the capture is taken while moving
  }
  // RMC track 119.27 deg in the first epoch (drivers' capture test reads the same sentence).
  EXPECT_NEAR(*fixes[0].course_rad * kRadToDeg, 119.27, 1e-9);
}

TEST(GpsFixAssembler, AnInvalidRmcMakesAQualityZeroFix) {
  GpsFixAssembler a(GeoFrame({0, 0, 0}));
  drivers::nmea::Gga gga;
  gga.has_time = true;
  gga.time_of_day_ns = 5;
  gga.has_position = true;
  gga.fix_quality = 1;
  gga.num_sats = 8;
  gga.hdop = 1;
  drivers::nmea::Rmc rmc;
  rmc.has_time = true;
  rmc.time_of_day_ns = 5;
  rmc.valid = false;
  EXPECT_FALSE(a.on_gga(gga).has_value());
  const auto f = a.on_rmc(rmc);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->fix_quality, 0);
  EXPECT_FALSE(f->course_rad.has_value());
  EXPECT_FALSE(a.on_rmc(rmc).has_value()) << "one fix per epoch";
}

// R_LS for a car heading `compass_deg` (level), in the device's local frame.
drivers::xsens::XsensData level_sample(double compass_deg, drivers::xsens::CoordinateFrame f) {
  drivers::xsens::XsensData d;
  d.present.rotation = d.present.gyro = d.present.accel = true;
  d.frame = f;
  const double h = compass_deg * kDegToRad;
  // Sensor x (forward) and y (left) in NED: forward (cos h, sin h, 0), left (sin h, -cos h, 0).
  const double fwd_ned[3] = {std::cos(h), std::sin(h), 0},
               left_ned[3] = {std::sin(h), -std::cos(h), 0};
  const double up_ned[3] = {0, 0, -1};
  auto to_local = [&](const double v[3], double out[3]) {
    using F = drivers::xsens::CoordinateFrame;
    if (f == F::ned) out[0] = v[0], out[1] = v[1], out[2] = v[2];
    if (f == F::enu) out[0] = v[1], out[1] = v[0], out[2] = -v[2];
    if (f == F::nwu) out[0] = v[0], out[1] = -v[1], out[2] = -v[2];
  };
  double c0[3] = {}, c1[3] = {}, c2[3] = {};
  to_local(fwd_ned, c0);
  to_local(left_ned, c1);
  to_local(up_ned, c2);
  for (int r = 0; r < 3; ++r)
    d.R_LS[3 * r] = c0[r], d.R_LS[3 * r + 1] = c1[r], d.R_LS[3 * r + 2] = c2[r];
  d.gyro_radps = {0, 0, 0.1};     // turning left (anticlockwise about up)
  d.accel_mps2 = {0, 0.5, 9.81};  // at rest the sensor's z (up) reads +g
  return d;
}

TEST(SensorAdapters, XsensHeadingIsTheCompassHeadingInEveryLocalFrame) {
  using F = drivers::xsens::CoordinateFrame;
  for (const F f : {F::ned, F::enu, F::nwu}) {
    for (const double h : {0.0, 30.0, 135.0, 270.0}) {
      ImuInput in;
      ASSERT_TRUE(to_imu_input(level_sample(h, f), in));
      ASSERT_TRUE(in.heading_rad.has_value());
      EXPECT_NEAR(angle_diff(*in.heading_rad, h * kDegToRad), 0, 1e-9) << int(f) << " " << h;
      EXPECT_NEAR(in.roll_rad, 0, 1e-9);
      EXPECT_NEAR(in.pitch_rad, 0, 1e-9);
      // FRD: a left turn is a negative (anticlockwise) rate about down; up-g reads -g on z.
      EXPECT_DOUBLE_EQ(in.gyro_radps[2], -0.1);
      EXPECT_DOUBLE_EQ(in.accel_mps2[1], -0.5);
      EXPECT_DOUBLE_EQ(in.accel_mps2[2], -9.81);
    }
  }
  drivers::xsens::XsensData no_orientation;
  ImuInput untouched;
  EXPECT_FALSE(to_imu_input(no_orientation, untouched));
}

}  // namespace
}  // namespace fsae::estimation
