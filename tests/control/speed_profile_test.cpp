#include "control/trajectory/speed_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace fsae::control::trajectory {
namespace {

constexpr SpeedConfig kConfig{10.0, 4.0, 2.5, 0.8, 1};

std::unique_ptr<map::Map> straight(std::size_t n, double spacing_m) {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  for (std::size_t i = 0; i < n; ++i) {
    m->waypoints[m->waypoint_count++] = {{0.0, static_cast<double>(i) * spacing_m}, 0.0};
  }
  return m;
}

TEST(ControlSpeedProfile, MengerCurvatureOfACircle) {
  const double r = 15.0;
  const map::EnuPoint a{r, 0}, b{0, r}, c{-r, 0};
  EXPECT_NEAR(menger_curvature_1pm(a, b, c), 1.0 / r, 1e-12);
  EXPECT_EQ(menger_curvature_1pm(a, a, c), 0.0);
  EXPECT_EQ(menger_curvature_1pm({0, 0}, {0, 1}, {0, 2}), 0.0);
}

TEST(ControlSpeedProfile, CurvesAreLimitedByLateralAcceleration) {
  // A closed 20 m circle of 32 waypoints: v = sqrt(a_lat R) = sqrt(4 * 20) = 8.94 m/s.
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  m->closed = true;
  for (int i = 0; i < 32; ++i) {
    const double a = 2.0 * M_PI * i / 32.0;
    m->waypoints[m->waypoint_count++] = {{20.0 * std::cos(a), 20.0 * std::sin(a)}, 0.0};
  }
  SpeedProfile p;
  build_speed_profile(*m, kConfig, p);
  for (std::size_t i = 0; i < 32; ++i) {
    EXPECT_NEAR(p.curvature_1pm[i], 0.05, 1e-9);
    EXPECT_NEAR(p.speed_mps[i], std::sqrt(80.0), 1e-9) << "a lap has no end to stop at";
  }
}

TEST(ControlSpeedProfile, DeceleratesIntoTheEndOfAnOpenMap) {
  auto m = straight(40, 5.0);  // 195 m
  SpeedProfile p;
  build_speed_profile(*m, kConfig, p);
  EXPECT_EQ(p.speed_mps[39], 0.0);
  for (std::size_t i = 0; i < 39; ++i) {
    const double d = (39.0 - static_cast<double>(i)) * 5.0;
    // v^2 = 2 a d with a = 2.5 m/s^2, capped at 10 m/s (written again here).
    EXPECT_NEAR(p.speed_mps[i], std::min(10.0, std::sqrt(2.0 * 2.5 * d)), 1e-9) << i;
  }
}

TEST(ControlSpeedProfile, PerWaypointLimitsAndBrakingBeforeThem) {
  auto m = straight(40, 5.0);
  m->waypoints[20].speed_limit_mps = 3.0;
  SpeedProfile p;
  build_speed_profile(*m, kConfig, p);
  EXPECT_DOUBLE_EQ(p.speed_mps[20], 3.0);
  EXPECT_NEAR(p.speed_mps[19], std::sqrt(9.0 + 2.0 * 2.5 * 5.0), 1e-9);
  EXPECT_NEAR(p.speed_mps[21], 10.0, 1e-9) << "no limit after the slow waypoint";
  // The loop's speed: the braking curve from the car to its next waypoint.
  EXPECT_NEAR(desired_speed_mps(p, kConfig, 20, 4.0), std::sqrt(9.0 + 2.0 * 2.5 * 4.0), 1e-9);
  EXPECT_NEAR(desired_speed_mps(p, kConfig, 20, 100.0), 10.0, 1e-9);
  // Creep speed near the end, so the car reaches the last waypoint's radius.
  EXPECT_DOUBLE_EQ(desired_speed_mps(p, kConfig, 39, 0.0), 0.8);
  EXPECT_DOUBLE_EQ(desired_speed_mps(p, kConfig, 40, 1.0), 0.0) << "past the end";
}

TEST(ControlSpeedProfile, ClosedLapBrakesAcrossTheWrap) {
  auto m = straight(10, 5.0);
  m->closed = true;
  m->waypoints[0].speed_limit_mps = 2.0;
  SpeedProfile p;
  build_speed_profile(*m, kConfig, p);
  // Waypoint 9 leads back 45 m to waypoint 0 (limit 2 m/s).
  EXPECT_NEAR(p.speed_mps[9], std::min(10.0, std::sqrt(4.0 + 2.0 * 2.5 * 45.0)), 1e-9);
}

}  // namespace
}  // namespace fsae::control::trajectory
