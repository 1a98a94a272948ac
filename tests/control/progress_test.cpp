#include "control/trajectory/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "control/controllers/angle.hpp"
#include "tests/control/kinematic_car.hpp"

namespace fsae::control::trajectory {
namespace {

using map::EnuPoint;

constexpr ProgressConfig kConfig{2.5, 8.0};

std::unique_ptr<map::Map> route(std::initializer_list<EnuPoint> points, bool closed = false) {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  m->closed = closed;
  for (const auto& p : points) m->waypoints[m->waypoint_count++] = {p, 0.0};
  return m;
}

TEST(ControlProgress, ReachedInsideTheRadiusNotOutside) {
  auto m = route({{0, 10}, {0, 20}});
  ProgressState s;
  start_progress(s, {0, 0});
  // Just outside 2.5 m short of the waypoint, then just inside (the radius written again here).
  update_progress(*m, kConfig, s, {0, 10 - 2.51});
  EXPECT_EQ(s.next, 0U);
  update_progress(*m, kConfig, s, {0, 10 - 2.49});
  EXPECT_EQ(s.next, 1U);
  EXPECT_EQ(s.reached_in_radius, 1U);
}

// The original's failure: a car whose turning circle carries it past a waypoint 3 m wide of it
// kept steering back to that waypoint and orbited it. With a car that steers for the waypoint
// it is heading for, progress must move on and the car must not circle.
TEST(ControlProgress, ACarPassingOutsideTheRadiusDoesNotOrbit) {
  auto m = route({{0, 20}, {0, 40}, {0, 60}});
  ProgressState s;
  test::KinematicCar car;
  car.east_m = 4.0;  // a 4 m offset, beyond the 2.5 m radius
  car.speed_mps = 6.0;
  start_progress(s, car.position());
  double turned_rad = 0.0;
  for (int i = 0; i < 2000 && !s.finished; ++i) {
    update_progress(*m, kConfig, s, car.position());
    if (s.finished) break;
    const EnuPoint wp = m->waypoints[s.next].pos;
    const double bearing = bearing_of(wp.east_m - car.east_m, wp.north_m - car.north_m);
    // A plain proportional steer, weak enough that the car cannot reach the first waypoint.
    const double before = car.heading_rad;
    car.step(0.05 * wrap_pi(bearing - car.heading_rad), 0.0, 0.0, 0.01);
    turned_rad += std::abs(wrap_pi(car.heading_rad - before));
  }
  EXPECT_TRUE(s.finished) << "stuck at waypoint " << s.next;
  EXPECT_GE(s.passed_outside_radius, 1U);
  EXPECT_LT(turned_rad, M_PI) << "the car circled";
}

TEST(ControlProgress, AWaypointStillAheadIsNotSkipped) {
  // A hairpin: waypoint 1 is close to where the car is while it still has to reach waypoint 0.
  auto m = route({{0, 20}, {6, 12}, {6, 0}});
  ProgressState s;
  start_progress(s, {0, 0});
  for (double n = 0.0; n < 17.0; n += 0.5) {
    update_progress(*m, kConfig, s, {3.0, n});  // passes within 3.0 m of waypoint 1
    ASSERT_EQ(s.next, 0U) << "skipped waypoint 0 at north " << n;
  }
  // Abreast of waypoint 0 but 3 m wide and not yet past its bisector: still heading for it.
  update_progress(*m, kConfig, s, {3.0, 17.0});
  EXPECT_EQ(s.next, 0U);
}

TEST(ControlProgress, FarOffTheRouteTheCarMustDriveToTheWaypoint) {
  auto m = route({{0, 10}, {0, 20}});
  ProgressState s;
  start_progress(s, {0, 0});
  // Past the line through waypoint 0 but 8.5 m away (capture 8 m): not passed.
  update_progress(*m, kConfig, s, {8.5, 11.0});
  EXPECT_EQ(s.next, 0U);
  update_progress(*m, kConfig, s, {7.5, 11.0});
  EXPECT_EQ(s.next, 1U);
}

TEST(ControlProgress, OpenMapFinishesClosedMapCountsLaps) {
  auto open = route({{0, 5}, {0, 10}});
  ProgressState s;
  start_progress(s, {0, 0});
  update_progress(*open, kConfig, s, {0, 5});
  update_progress(*open, kConfig, s, {0, 10});
  EXPECT_TRUE(s.finished);

  auto lap = route({{0, 10}, {10, 10}, {10, 0}, {0, 0}}, true);
  start_progress(s, {0, -1});
  const EnuPoint path[] = {{0, 10}, {10, 10}, {10, 0}, {0, 0}, {0, 10}, {10, 10}};
  for (const auto& p : path) update_progress(*lap, kConfig, s, p);
  EXPECT_FALSE(s.finished);
  EXPECT_EQ(s.laps, 1U);
  EXPECT_EQ(s.next, 2U);
  EXPECT_EQ(previous_point(*lap, s).east_m, 10.0);
}

// After recording a lap the car stands where the recording stopped, a little past the first
// waypoint: the run must drive on round the lap, not turn back for the waypoint behind it.
TEST(ControlProgress, ARunOnALapStartsAtTheSegmentTheCarIsOn) {
  auto lap = route({{0, 10}, {10, 10}, {10, 0}, {0, 0}}, true);
  const double east = std::numbers::pi / 2, west = 3 * std::numbers::pi / 2;
  ProgressState s;
  start_progress(*lap, kConfig, s, {2.65, 10}, east);
  EXPECT_EQ(s.next, 1U);
  EXPECT_EQ(previous_point(*lap, s).east_m, 0.0);
  // Facing the other way, the segment under the car runs backwards, the one 7.35 m away runs
  // square to the car, and the one running its way is 10 m off, beyond the 8 m capture: so the
  // first waypoint it is.
  start_progress(*lap, kConfig, s, {2.65, 10}, west);
  EXPECT_EQ(s.next, 0U);
  // 45 degrees (written again here) off the segment's direction, just inside and just outside.
  const double deg = std::numbers::pi / 180;
  start_progress(*lap, kConfig, s, {2.65, 10}, east - 44.9 * deg);
  EXPECT_EQ(s.next, 1U);
  start_progress(*lap, kConfig, s, {2.65, 10}, east - 45.1 * deg);
  EXPECT_EQ(s.next, 0U);
  // The capture distance (8 m, written again here), just inside and just outside.
  start_progress(*lap, kConfig, s, {5, 10 + 7.99}, east);
  EXPECT_EQ(s.next, 1U);
  start_progress(*lap, kConfig, s, {5, 10 + 8.01}, east);
  EXPECT_EQ(s.next, 0U);
  // An open map is driven from its start, wherever the car stands.
  auto open = route({{0, 10}, {10, 10}, {10, 0}});
  start_progress(*open, kConfig, s, {2.65, 10}, east);
  EXPECT_EQ(s.next, 0U);
}

TEST(ControlProgress, ALapStartedMidwayCountsOnComingBackToItsFirstWaypoint) {
  auto lap = route({{0, 10}, {10, 10}, {10, 0}, {0, 0}}, true);
  ProgressState s;
  start_progress(*lap, kConfig, s, {2.65, 10}, std::numbers::pi / 2);
  for (const EnuPoint p : {EnuPoint{10, 10}, EnuPoint{10, 0}, EnuPoint{0, 0}}) {
    update_progress(*lap, kConfig, s, p);
  }
  EXPECT_EQ(s.next, 0U);
  EXPECT_EQ(s.laps, 0U) << "wrapping to the first waypoint is not yet a lap";
  EXPECT_EQ(previous_point(*lap, s).north_m, 0.0) << "coming from the last waypoint";
  update_progress(*lap, kConfig, s, {0, 10});
  EXPECT_EQ(s.next, 1U);
  EXPECT_EQ(s.laps, 1U);
}

TEST(ControlProgress, EmptyMapIsFinished) {
  map::Map m;
  ProgressState s;
  start_progress(s, {0, 0});
  update_progress(m, kConfig, s, {0, 0});
  EXPECT_TRUE(s.finished);
}

}  // namespace
}  // namespace fsae::control::trajectory
