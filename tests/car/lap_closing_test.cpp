// A finished recording as a map (car/cycle/lap_closing.hpp): a lap recorded on past its start
// is cut at its return, so its closing chord never runs backwards.
#include "car/cycle/lap_closing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fsae::car {
namespace {

constexpr double kSpacingM = 5.5;

// Waypoints every kSpacingM round a 20 m radius circle from its south point, `laps` times round.
msg::Map circle(double laps) {
  msg::Map m{};
  const double r_m = 20.0, step_rad = kSpacingM / r_m;
  for (double a = 0; a <= 2 * std::numbers::pi * laps + 1e-9; a += step_rad) {
    m.waypoints[m.waypoint_count++].pos = {-r_m * std::sin(a), 20.0 - r_m * std::cos(a)};
  }
  return m;
}

double from_start_m(const msg::Map& m, std::size_t k) {
  return std::hypot(m.waypoints[k].pos.east_m - m.waypoints[0].pos.east_m,
                    m.waypoints[k].pos.north_m - m.waypoints[0].pos.north_m);
}

TEST(LapClosing, ALapRecordedOnPastItsStartIsCutAtItsReturn) {
  // The e2e run that could not set off (2026-12-21): waypoints 33 and 34 lay over 0 and 1.
  msg::Map m = circle(1.0);
  const std::size_t one_lap = m.waypoint_count;
  m = circle(1.2);
  ASSERT_GT(m.waypoint_count, one_lap + 2);
  close_recorded_lap(m, kSpacingM);
  EXPECT_TRUE(m.closed);
  EXPECT_EQ(m.waypoint_count, one_lap) << "cut at the first waypoint back over the start";
  for (std::size_t k = m.waypoint_count / 2; k < m.waypoint_count; ++k) {
    EXPECT_GT(from_start_m(m, k), 0.5 * kSpacingM) << "waypoint " << k << " lies over the start";
  }
}

TEST(LapClosing, ALapStoppedShortOfItsStartIsClosedWithEveryWaypoint) {
  msg::Map m = circle(0.95);  // ends 10 m short of its start
  const std::size_t n = m.waypoint_count;
  close_recorded_lap(m, kSpacingM);
  EXPECT_TRUE(m.closed) << "the last waypoint is within two spacings of the start";
  EXPECT_EQ(m.waypoint_count, n);
}

TEST(LapClosing, AnOpenRouteStaysOpenAndWhole) {
  msg::Map m = circle(0.5);  // half a circle: it ends 40 m from where it began
  const std::size_t n = m.waypoint_count;
  close_recorded_lap(m, kSpacingM);
  EXPECT_FALSE(m.closed);
  EXPECT_EQ(m.waypoint_count, n);
}

TEST(LapClosing, AShortRecordingIsNeverCut) {
  msg::Map m{};
  for (int i = 0; i < 5; ++i) m.waypoints[m.waypoint_count++].pos = {0.0, 0.1 * i};
  close_recorded_lap(m, kSpacingM);
  EXPECT_EQ(m.waypoint_count, 5U);
}

}  // namespace
}  // namespace fsae::car
