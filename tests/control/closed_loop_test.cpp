// control/ alone driving a kinematic car around a recorded map: the whole chain (progress,
// spline, speed profile, steering, throttle, brake, stop and hold) with figures checked against
// bounds. The full drive against the simulator and the estimator is issue 7's benchmark.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/control_step.hpp"
#include "tests/control/control_step_util.hpp"
#include "tests/control/kinematic_car.hpp"
#include "tests/control/track.hpp"

namespace fsae::control {
namespace {

using map::EnuPoint;

struct RunResult {
  bool held = false;
  double xtrack_rms_m = 0.0;
  double xtrack_max_m = 0.0;
  double max_speed_mps = 0.0;
  double time_s = 0.0;
  bool throttle_and_brake = false;
};

RunResult drive(LateralController lateral) {
  ControlConfig c = test::default_config();
  c.lateral = lateral;
  const std::vector<EnuPoint> line = test::rounded_rectangle();
  auto m = test::record_route(line);
  auto pm = std::make_unique<PreparedMap>();
  prepare_map(*m, c.speed, *pm);

  test::KinematicCar car;
  ControlState s;
  RunResult r;
  double sum2 = 0.0;
  std::size_t n = 0;
  const std::int64_t dt_ns = 10 * test::kMs;
  for (std::int64_t k = 1; k < 12'000; ++k) {  // up to 120 s at 100 Hz
    ControlInput in = test::healthy(k * dt_ns, car.position(), car.speed_mps);
    in.estimate.heading_rad = car.heading_rad;
    const ControlOutput out = control_step(c, *pm, s, in);
    if (out.command.throttle > 0.0 && out.command.brake > 0.0) r.throttle_and_brake = true;
    car.step(out.command.steering, out.command.throttle, out.command.brake, 0.01);
    if (k > 300 && out.mode == ControlMode::following) {  // after the first 3 s
      const double e = test::distance_to_line(line, car.position());
      sum2 += e * e;
      ++n;
      r.xtrack_max_m = std::max(r.xtrack_max_m, e);
    }
    r.max_speed_mps = std::max(r.max_speed_mps, car.speed_mps);
    if (out.mode == ControlMode::holding) {
      r.held = true;
      r.time_s = static_cast<double>(k) * 0.01;
      break;
    }
  }
  r.xtrack_rms_m = n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : 1e9;
  return r;
}

// Bounds for a noise-free car and estimate: the figures this gives (printed) are well inside.
void expect_follows_and_holds(LateralController lateral, const char* name) {
  const RunResult r = drive(lateral);
  std::printf("%s: xtrack rms %.3f m max %.3f m, top %.2f m/s, %.1f s\n", name, r.xtrack_rms_m,
              r.xtrack_max_m, r.max_speed_mps, r.time_s);
  EXPECT_TRUE(r.held) << "did not finish and hold";
  EXPECT_LT(r.xtrack_rms_m, 0.5);
  EXPECT_LT(r.xtrack_max_m, 1.5);
  EXPECT_GT(r.max_speed_mps, 5.0);
  EXPECT_FALSE(r.throttle_and_brake);
}

TEST(ControlClosedLoop, HeadingPidFollowsTheRecordedMapAndStopsAtItsEnd) {
  expect_follows_and_holds(LateralController::heading_pid, "heading_pid");
}

TEST(ControlClosedLoop, StanleyFollowsTheRecordedMapAndStopsAtItsEnd) {
  expect_follows_and_holds(LateralController::stanley, "stanley");
}

TEST(ControlClosedLoop, LqrFollowsTheRecordedMapAndStopsAtItsEnd) {
  expect_follows_and_holds(LateralController::lqr, "lqr");
}

// Progress moves on inside a waypoint's radius, before the centre of mass reaches it: the LQR's
// route point must then stay on the segment the car is still on. Taken on the new segment
// (behind its start, its end tangent standing in), the heading error stepped by the turn at
// every waypoint of a corner (0.25 rad measured in fsae-bench-drive). The path's own heading
// changes by v k dt, about 0.01 rad per step here; the bound leaves room for that, not for a step.
TEST(ControlClosedLoop, LqrHeadingErrorHasNoStepsAtWaypoints) {
  ControlConfig c = test::default_config();
  c.lateral = LateralController::lqr;
  const std::vector<EnuPoint> line = test::rounded_rectangle();
  auto m = test::record_route(line);
  auto pm = std::make_unique<PreparedMap>();
  prepare_map(*m, c.speed, *pm);
  test::KinematicCar car;
  ControlState s;
  double last_rad = 0.0, largest_rad = 0.0;
  int compared = 0;
  for (std::int64_t k = 1; k < 6000; ++k) {
    ControlInput in = test::healthy(k * 10 * test::kMs, car.position(), car.speed_mps);
    in.estimate.heading_rad = car.heading_rad;
    const ControlOutput out = control_step(c, *pm, s, in);
    car.step(out.command.steering, out.command.throttle, out.command.brake, 0.01);
    if (out.mode != ControlMode::following) break;
    const double gain = controllers::lqr_gains_at(c.lqr, car.speed_mps).k[2];
    const double heading_error_rad = s.lqr.heading_term_rad / gain;
    if (k > 300) {
      largest_rad = std::max(largest_rad, std::fabs(heading_error_rad - last_rad));
      ++compared;
    }
    last_rad = heading_error_rad;
  }
  EXPECT_GT(compared, 1000);
  EXPECT_LT(largest_rad, 0.05);
  std::printf("lqr: largest heading-error change per step %.4f rad\n", largest_rad);
}

}  // namespace
}  // namespace fsae::control
