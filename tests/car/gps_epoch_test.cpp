// The GPS epoch assembly (drivers/nmea: GGA + RMC + GST of one UTC time -> one epoch) and the
// drivers' messages into the filters' inputs (car/adapt): epochs into fixes (the QStarz
// capture), Xsens orientation in each local frame into a compass heading and FRD rates.
#include "drivers/nmea/gps_epoch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <vector>

#include "car/adapt/gps_input.hpp"
#include "car/adapt/sensor_inputs.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "estimation/angles.hpp"
#include "tests/support/shared_files.hpp"

namespace fsae::car::adapt {
namespace {

using drivers::nmea::GpsEpoch;
using drivers::nmea::GpsEpochAssembler;
using estimation::angle_diff;
using estimation::GeoFrame;
using estimation::GpsInput;
using estimation::ImuInput;
using estimation::kDegToRad;
using estimation::kRadToDeg;

const std::string kCapture = fsae::test::shared_file("captures/qstarz-bt-q818.nmea");

TEST(GpsEpoch, EveryEpochOfTheQstarzCaptureBecomesOneFix) {
  if (kCapture.empty()) GTEST_SKIP() << "captures/qstarz-bt-q818.nmea not found";
  std::ifstream in(kCapture, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // The datum at the capture's first GGA: 34 01.9764 N, 117 44.8274 W, 234.7 m + -33.2 m.
  const GeoFrame frame({34.03294, -117.74712333, 201.5});
  GpsEpochAssembler assembler;
  drivers::nmea::Parser parser;
  std::vector<GpsInput> fixes;
  std::vector<GpsEpoch> epochs;
  std::int64_t rx = 0;
  parser.feed({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
              [&](const auto& m) {
                using T = std::remove_cvref_t<decltype(m)>;
                std::optional<GpsEpoch> e;
                if constexpr (std::is_same_v<T, drivers::nmea::Gga>) {
                  T copy = m;
                  copy.rx_time_ns = ++rx;
                  e = assembler.on_gga(copy);
                } else if constexpr (std::is_same_v<T, drivers::nmea::Rmc>) {
                  T copy = m;
                  copy.rx_time_ns = ++rx;
                  e = assembler.on_rmc(copy);
                }
                if (e) epochs.push_back(*e), fixes.push_back(to_gps_input(*e, frame));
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
  EXPECT_NEAR(epochs[0].track_deg, 119.27, 1e-9);
  // Each epoch: its two sentences read one after the other; the epoch carries both reads.
  for (const GpsEpoch& e : epochs) {
    EXPECT_EQ(e.rx_time_ns, e.first_read_ns + 1);
    EXPECT_TRUE(e.valid);
    EXPECT_NEAR(e.lat_deg, 34.03294, 1e-3);  // degrees, as the receiver sent them
  }
}

drivers::nmea::Gga gga_at(std::int64_t time_ns, std::int64_t rx_ns) {
  drivers::nmea::Gga gga;
  gga.rx_time_ns = rx_ns;
  gga.has_time = true;
  gga.time_of_day_ns = time_ns;
  gga.has_position = true;
  gga.lat_deg = 1.0;
  gga.lon_deg = 2.0;
  gga.fix_quality = 4;
  gga.num_sats = 12;
  gga.hdop = 0.7;
  gga.has_alt = true;
  gga.alt_msl_m = 20;
  gga.has_geoid_sep = true;
  gga.geoid_sep_m = -30;
  return gga;
}

drivers::nmea::Rmc rmc_at(std::int64_t time_ns, std::int64_t rx_ns) {
  drivers::nmea::Rmc rmc;
  rmc.rx_time_ns = rx_ns;
  rmc.has_time = true;
  rmc.time_of_day_ns = time_ns;
  rmc.valid = true;
  rmc.has_speed = true;
  rmc.speed_mps = 3.5;
  return rmc;
}

TEST(GpsEpoch, AGstOfTheSameTimeIsFoldedInAndItsReadIsTheFirst) {
  GpsEpochAssembler a;
  drivers::nmea::Gst gst;
  gst.rx_time_ns = 100;
  gst.has_time = true;
  gst.time_of_day_ns = 7;
  gst.sigma_lat_m = 0.4;
  gst.sigma_lon_m = 0.9;
  a.on_gst(gst);
  EXPECT_FALSE(a.on_rmc(rmc_at(7, 110)).has_value());
  const auto e = a.on_gga(gga_at(7, 120));
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->first_read_ns, 100);
  EXPECT_EQ(e->rx_time_ns, 120);
  ASSERT_TRUE(e->has_sigma);
  EXPECT_DOUBLE_EQ(e->sigma_m, 0.9);  // the larger of the two
  EXPECT_DOUBLE_EQ(e->alt_m, -10.0);  // MSL + geoid separation: above the ellipsoid
  EXPECT_EQ(e->fix_quality, 4);
  EXPECT_FALSE(e->has_track);
  const GpsInput f = to_gps_input(*e, GeoFrame({1.0, 2.0, 0}));
  ASSERT_TRUE(f.pos_sigma_m.has_value());
  EXPECT_DOUBLE_EQ(*f.pos_sigma_m, 0.9);
  EXPECT_DOUBLE_EQ(f.speed_mps, 3.5);
  EXPECT_FALSE(f.course_rad.has_value());
  // The next epoch starts afresh: its GST sigma is not carried over.
  EXPECT_FALSE(a.on_gga(gga_at(8, 130)).has_value());
  const auto next = a.on_rmc(rmc_at(8, 140));
  ASSERT_TRUE(next.has_value());
  EXPECT_FALSE(next->has_sigma);
  EXPECT_EQ(next->first_read_ns, 130);
}

TEST(GpsEpoch, ASentenceWithoutATimeCannotBePaired) {
  GpsEpochAssembler a;
  drivers::nmea::Gga gga = gga_at(5, 1);
  gga.has_time = false;
  EXPECT_FALSE(a.on_gga(gga).has_value());
  EXPECT_FALSE(a.on_rmc(rmc_at(5, 2)).has_value()) << "the GGA was not kept";
}

TEST(GpsEpoch, AnInvalidRmcMakesAQualityZeroFix) {
  GpsEpochAssembler a;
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
  const auto e = a.on_rmc(rmc);
  ASSERT_TRUE(e.has_value());
  EXPECT_FALSE(e->valid);
  EXPECT_EQ(e->fix_quality, 0);
  const GpsInput f = to_gps_input(*e, GeoFrame({0, 0, 0}));
  EXPECT_EQ(f.fix_quality, 0);
  EXPECT_FALSE(f.course_rad.has_value());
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

TEST(ImuAdapter, XsensHeadingIsTheCompassHeadingInEveryLocalFrame) {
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
}  // namespace fsae::car::adapt
