// The mission's figures from scripted truth rows: laps split at each pass of the start, each
// lap's cross-track error, the stopping distance and time, and the braking-distance limit.
#include "tests/mission/laps.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/vehicle/vehicle_params.hpp"
#include "tests/mission/report.hpp"

namespace fsae::mission {
namespace {

constexpr double kRowS = 0.01;  // truth.csv's 10 ms rows

// A car on a circle of radius_m around (0, 10), starting at the bottom (0, 0) heading east
// after rest_s at rest, for laps turns at speed_mps.
std::vector<TruthSample> circle(double radius_m, double speed_mps, double laps, double rest_s) {
  std::vector<TruthSample> rows;
  const double lap_s = 2 * std::numbers::pi * radius_m / speed_mps;
  for (double t = 0; t < rest_s + laps * lap_s; t += kRowS) {
    const double moving_s = std::max(0.0, t - rest_s);
    const double a = -std::numbers::pi / 2 + 2 * std::numbers::pi * moving_s / lap_s;
    TruthSample r;
    r.time_s = t;
    r.east_m = radius_m * std::cos(a);
    r.north_m = 10 + radius_m * std::sin(a);
    r.speed_mps = t < rest_s ? 0 : speed_mps;
    rows.push_back(r);
  }
  return rows;
}

TEST(MissionLaps, SplitsAtEachPassOfTheStartAndTimesThem) {
  const auto rows = circle(10, 5, 2.5, 1.0);
  const auto laps = split_laps(rows, {0, 0}, 4.0, 15.0);
  ASSERT_EQ(laps.size(), 2U);  // the half lap at the end is not a lap
  const double lap_s = 2 * std::numbers::pi * 10 / 5;
  for (const Lap& l : laps) EXPECT_NEAR(l.lap_s, lap_s, 2 * kRowS);
  EXPECT_NEAR(rows[laps[0].begin].time_s, 1.0, kRowS);  // from the first move, not the rest
  EXPECT_EQ(laps[1].begin, laps[0].end);
}

TEST(MissionLaps, ARunThatStopsAtTheStartEndsItsLastLapThere) {
  auto rows = circle(10, 5, 2.0, 0.0);
  for (int i = 0; i < 100; ++i) {  // then a second at rest where it stopped
    TruthSample r = rows.back();
    r.time_s += kRowS;
    r.speed_mps = 0;
    rows.push_back(r);
  }
  EXPECT_EQ(split_laps(rows, {0, 0}, 4.0, 15.0).size(), 2U);
}

TEST(MissionLaps, APassCountsOnlyWithinTheNearDistance) {
  // Start 3.9 m and 4.1 m off a circle the car drives: inside and just outside near_m = 4.
  const auto rows = circle(10, 5, 1.5, 0.0);
  EXPECT_EQ(split_laps(rows, {0, -3.9}, 4.0, 15.0).size(), 1U);
  EXPECT_EQ(split_laps(rows, {0, -4.1}, 4.0, 15.0).size(), 0U);
}

TEST(MissionLaps, CrossTrackAgainstTheRecordedPath) {
  const auto recorded = circle(10, 5, 1.0, 0.0);
  const auto path = thin_path(recorded, 0.2);
  // 62.8 m: rows 0.05 m apart, so one point every 0.25 m: 252 with the first.
  ASSERT_EQ(path.size(), 252U);
  const auto driven = circle(10.5, 5, 1.2, 0.0);
  const auto laps = split_laps(driven, {0, -0.5}, 4.0, 15.0);
  ASSERT_EQ(laps.size(), 1U);
  const CrossTrack x = cross_track(driven, laps[0], path, true);
  EXPECT_NEAR(x.rms_m, 0.5, 0.005);
  EXPECT_NEAR(x.max_m, 0.5, 0.005);
}

TEST(MissionLaps, StoppingDistanceAndTimeFromTheEvent) {
  // 10 m/s, then 5 m/s^2 of braking from t = 1 s: 2 s and 10 m to a standstill.
  std::vector<TruthSample> rows;
  double x = 0;
  for (double t = 0; t < 5; t += kRowS) {
    const double v = t < 1 ? 10 : std::max(0.0, 10 - 5 * (t - 1));
    TruthSample r;
    r.time_s = t;
    r.east_m = x;
    r.speed_mps = v;
    rows.push_back(r);
    x += v * kRowS;
  }
  const Stopping s = stopping(rows, 1.0);
  ASSERT_TRUE(s.reached);
  EXPECT_NEAR(s.to_standstill_s, 2.0, 2 * kRowS);
  EXPECT_NEAR(s.distance_m, 10.0, 0.1);
  // From t = 0: the first second at 10 m/s as well.
  EXPECT_NEAR(stopping(rows, 0.0).distance_m, 20.0, 0.2);
  rows.resize(150);  // cut at t = 1.5 s, still moving
  EXPECT_FALSE(stopping(rows, 1.0).reached);
}

TEST(MissionLimits, BrakingDistanceFromTheDeclaredVehicle) {
  sim::VehicleParams v = sim::vehicle_section().defaults();
  v.mass_kg = 325;
  v.brake_force_max_n = 3200;
  v.brake_lag_s = 0.15;
  v.friction_coefficient = 1.3;
  // 10 m/s: 1.5 m of lag, then 100 / (2 * 3200 / 325) = 5.078 m.
  EXPECT_NEAR(braking_distance_m(v, 10), 6.578, 0.001);
  // Tyres of mu 0.5 cap the deceleration at 4.903 m/s^2: 1.5 + 100 / 9.807 m.
  v.friction_coefficient = 0.5;
  EXPECT_NEAR(braking_distance_m(v, 10), 11.697, 0.001);
  EXPECT_DOUBLE_EQ(braking_distance_m(v, 0), 0.0);
}

}  // namespace
}  // namespace fsae::mission
