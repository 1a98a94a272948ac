// The bound checked against the simulator: the simulated car, driven along the bound's line at
// the bound's speeds with perfect state, laps within 5 % of the bound and stays on the track.
// A car that beat the bound by more than the discretisation would show the bound is not one.
#include <gtest/gtest.h>

#include <cstdio>

#include "line_follower.hpp"
#include "racing_fixtures.hpp"

namespace fsae::control::racing {
namespace {

void drive(const char* name, double grip_fraction) {
  SCOPED_TRACE(name);
  const auto scenario = test::committed_scenario(name);
  RacingConfig rc = test::default_racing();
  rc.grip_fraction = grip_fraction;
  const LapBound b = compute_lap_bound(sim::tools::track_input_from(scenario.track),
                                       sim::tools::car_limits_from(scenario.vehicle), rc);
  const test::LineDrive d = test::drive_bound(b, scenario.vehicle, scenario.track, rc.car_width_m);
  std::printf(
      "[ figures  ] %s grip %.2f: bound %.2f s, simulated lap %.2f s (%.3f x bound), max off "
      "line %.2f m, min edge clearance %.2f m, peak lateral %.2f g, peak longitudinal %.2f g\n",
      name, grip_fraction, d.bound_s, d.lap_time_s, d.lap_time_s / d.bound_s, d.max_off_line_m,
      d.min_edge_clearance_m, d.peak_lat_g, d.peak_long_g);
  ASSERT_TRUE(d.completed);
  EXPECT_LE(d.lap_time_s, 1.05 * d.bound_s);
  // The lap starts flying at the bound's start speed; the sim car may gain a little on a
  // point mass only through discretisation, not 2 %.
  EXPECT_GE(d.lap_time_s, 0.98 * d.bound_s);
  EXPECT_GE(d.min_edge_clearance_m, 0.0) << "the car's side left the road";
}

TEST(RacingBoundDrive, PaperLoopAtFullGrip) {
  drive("paper-loop", 1.0);
}
TEST(RacingBoundDrive, AutocrossAtFullGrip) {
  drive("autocross", 1.0);
}

}  // namespace
}  // namespace fsae::control::racing
