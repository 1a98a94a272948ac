// The corridor and the minimum-curvature line: inside the edges less the car and margin, less
// curvature than the centre line, and refused (with the place) where the car cannot turn.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "racing_fixtures.hpp"

namespace fsae::control::racing {
namespace {

using test::circle_track;
using test::default_racing;
using test::frictionless_car;
using test::simulated_car;

constexpr double kG = 9.81;

std::string message_of(const TrackInput& t, const CarLimits& car, const RacingConfig& rc) {
  try {
    (void)compute_lap_bound(t, car, rc);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The line stays inside the scenario's own edges (the simulator's Track, not the corridor's
// resampling) less half the car and the margin, and turns less than the centre line.
TEST(RacingLine, StaysInsideTheEdgesAndTurnsLessThanTheCentreLine) {
  const RacingConfig rc = default_racing();
  const double inset_m = 0.5 * rc.car_width_m + rc.edge_margin_m;
  for (const char* name : {"paper-loop", "autocross"}) {
    SCOPED_TRACE(name);
    const auto scenario = test::committed_scenario(name);
    const LapBound b =
        compute_lap_bound(sim::tools::track_input_from(scenario.track), simulated_car(), rc);
    EXPECT_TRUE(b.line.solver_converged);
    int on_an_edge = 0;
    for (std::size_t i = 0; i < b.line.east_m.size(); ++i) {
      const auto& q = b.corridor.points[i];
      ASSERT_GE(b.line.offset_m[i], q.min_offset_m - 1e-12);
      ASSERT_LE(b.line.offset_m[i], q.max_offset_m + 1e-12);
      if (b.line.offset_m[i] > q.max_offset_m - 1e-9 || b.line.offset_m[i] < q.min_offset_m + 1e-9)
        ++on_an_edge;
      const auto where = scenario.track.locate(b.line.east_m[i], b.line.north_m[i]);
      ASSERT_LE(std::abs(where.offset_m), where.half_width_m - inset_m + 1e-9)
          << "point " << i << " at station " << where.station_m;
    }
    EXPECT_GT(on_an_edge, 0) << "the line uses the width it is given";
    EXPECT_LT(b.line_squared_curvature, 0.9 * b.centre_squared_curvature);
  }
}

TEST(RacingLine, StraightCorridorKeepsTheCentre) {
  TrackInput t;
  for (int i = 0; i < 6; ++i) t.points.push_back({0.0, 10.0 * i, 3.0, 3.0});
  const LapBound b = compute_lap_bound(t, simulated_car(), default_racing());
  for (const double a : b.line.offset_m) EXPECT_NEAR(a, 0.0, 1e-9);
}

// A circular track: the least-curved line is its outer edge less the inset, and the lap there
// runs at sqrt(mu g R_line) for 2 pi R_line / v. The lap time grows as sqrt(R), so the line
// search picks the inner edge instead.
TEST(RacingLine, CircleTrackMinimumCurvatureOnTheOuterEdgeFastestOnTheInner) {
  RacingConfig rc = default_racing();
  const double r = 20, half = 4;
  const double inset = 0.5 * rc.car_width_m + rc.edge_margin_m;
  const CarLimits car = frictionless_car();
  // 126 points 0.997 m apart: the 1 m resampling lands on the vertices, so every corridor point
  // lies on the circle (between vertices a chord's sagitta would add curvature noise).
  const TrackInput circle = circle_track(r, 126, half);
  // The lap is the 126-gon's: chords 2 R sin(pi / n), each vertex's circle of radius R.
  const auto lap_on = [&](double radius) {
    return 126 * 2 * radius * std::sin(std::numbers::pi / 126) /
           std::sqrt(car.friction_coefficient * kG * radius);
  };
  for (const bool search : {false, true}) {
    SCOPED_TRACE(search ? "line search" : "minimum curvature");
    rc.line_search = search;
    const LapBound b = compute_lap_bound(circle, car, rc);
    ASSERT_EQ(b.corridor.points.size(), 126u);
    const double offset = search ? half - inset : -(half - inset);  // + left: inside
    const double r_line = r - offset;
    for (const double a : b.line.offset_m) EXPECT_NEAR(a, offset, 1e-6);
    EXPECT_NEAR(b.profile.lap_time_s, lap_on(r_line), 1e-6 * lap_on(r_line));
    EXPECT_NEAR(b.profile.lap_time_s,
                2 * std::numbers::pi * std::sqrt(r_line / (car.friction_coefficient * kG)),
                1e-3 * lap_on(r_line));
    EXPECT_NEAR(b.min_radius_m, r_line, 1e-5);
    EXPECT_NEAR(b.min_curvature_lap_s, lap_on(r + half - inset), 1e-6 * lap_on(r));
    EXPECT_EQ(b.length_weight_pm3 > 0, search);
  }
}

TEST(RacingLine, TighterThanTheTurningCircleIsRefusedWithThePlace) {
  const CarLimits car = simulated_car();
  const double turning_m = turning_radius_m(car);
  ASSERT_NEAR(turning_m, car.wheelbase_m / std::tan(car.steer_lock_rad), 1e-12);
  RacingConfig rc = default_racing();
  // A 2.5 m circle 2.2 m wide: the widest line (2.6 m) is still inside the turning circle.
  const TrackInput tight = circle_track(2.5, 60, 1.1);
  ASSERT_LT(2.5 + 0.1, turning_m);
  try {
    (void)compute_lap_bound(tight, car, rc);
    ADD_FAILURE() << "a track tighter than the car was accepted";
  } catch (const TooTightError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("too tight for the car at station"), std::string::npos) << what;
    EXPECT_NE(what.find("turning circle"), std::string::npos) << what;
    EXPECT_NEAR(e.radius_m, 2.6, 0.05);
    EXPECT_GE(e.station_m, 0.0);
  }
  // The same centre line with room to swing wide is driven on a line inside its edges.
  const TrackInput roomy = circle_track(2.5, 60, 3.0);
  const LapBound b = compute_lap_bound(roomy, car, rc);
  EXPECT_GE(b.min_radius_m, turning_m);
  EXPECT_LT(2.5, turning_m);
}

TEST(RacingLine, BadTracksAreNamed) {
  const CarLimits car = simulated_car();
  const RacingConfig rc = default_racing();
  TrackInput two;
  two.points = {{0, 0, 3, 3}, {0, 10, 3, 3}};
  EXPECT_NE(message_of(two, car, rc).find("2 centre-line point(s); a line needs at least 3"),
            std::string::npos);
  TrackInput narrow;
  narrow.points = {{0, 0, 3, 3}, {0, 10, 0.9, 0.9}, {0, 20, 3, 3}};
  const std::string what = message_of(narrow, car, rc);
  EXPECT_NE(what.find("point 1 (E 0, N 10)"), std::string::npos) << what;
  EXPECT_NE(what.find("narrower than the car plus margins (2 m"), std::string::npos) << what;
  TrackInput repeated;
  repeated.points = {{0, 0, 3, 3}, {0, 10, 3, 3}, {0, 10, 3, 3}};
  EXPECT_NE(message_of(repeated, car, rc).find("point 2 repeats point 1"), std::string::npos);
  TrackInput fine = narrow;
  fine.points[1].left_m = fine.points[1].right_m = 1.0;  // exactly the car plus margins
  EXPECT_EQ(message_of(fine, car, rc), "");
}

}  // namespace
}  // namespace fsae::control::racing
