// control/ driving a map with road edges (issue 17 item 2): prepare_map puts the map's racing
// line in place of its waypoints, so the kinematic car follows the line inside the edges, not
// the recorded centre line. Figures printed; bounds stated here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "control/control_step.hpp"
#include "control/racing/map_line.hpp"
#include "tests/control/control_step_util.hpp"
#include "tests/control/kinematic_car.hpp"
#include "tests/control/track.hpp"

namespace fsae::control {
namespace {

using map::EnuPoint;

struct Drive {
  double to_line_rms_m = 0;
  double to_centre_rms_m = 0;
  double to_centre_max_m = 0;
  bool held = false;
};

// The rounded rectangle recorded every 5.5 m, 3 m of road each side of every waypoint.
std::unique_ptr<map::Map> edged_rectangle(const std::vector<EnuPoint>& centre) {
  auto m = test::record_route(centre);
  for (std::size_t i = 0; i < m->waypoint_count; ++i) {
    m->waypoints[i].left_edge_m = 3.0;
    m->waypoints[i].right_edge_m = 3.0;
  }
  return m;
}

Drive drive(const map::Map& m, const std::vector<EnuPoint>& line,
            const std::vector<EnuPoint>& centre) {
  const ControlConfig c = test::default_config();
  auto pm = std::make_unique<PreparedMap>();
  EXPECT_TRUE(prepare_map(m, c, *pm).ok());
  test::KinematicCar car;
  ControlState s;
  Drive d;
  double line2 = 0, centre2 = 0;
  std::size_t n = 0;
  for (std::int64_t k = 1; k < 12'000; ++k) {  // up to 120 s at 100 Hz
    ControlInput in = test::healthy(k * 10 * test::kMs, car.position(), car.speed_mps);
    in.estimate.heading_rad = car.heading_rad;
    const ControlOutput out = control_step(c, *pm, s, in);
    car.step(out.command.steering, out.command.throttle, out.command.brake, 0.01);
    if (k > 300 && out.mode == ControlMode::following) {  // after the first 3 s
      const double el = test::distance_to_line(line, car.position());
      const double ec = test::distance_to_line(centre, car.position());
      line2 += el * el;
      centre2 += ec * ec;
      d.to_centre_max_m = std::max(d.to_centre_max_m, ec);
      ++n;
    }
    if (out.mode == ControlMode::holding) {
      d.held = true;
      break;
    }
  }
  d.to_line_rms_m = n > 0 ? std::sqrt(line2 / static_cast<double>(n)) : 1e9;
  d.to_centre_rms_m = n > 0 ? std::sqrt(centre2 / static_cast<double>(n)) : 0;
  return d;
}

TEST(ControlRacingLineDrive, AMapWithEdgesIsDrivenOnItsLineNotItsCentre) {
  const std::vector<EnuPoint> centre = test::rounded_rectangle();
  auto m = edged_rectangle(centre);
  const ControlParams p = default_control_params();
  const racing::MapLineResult r =
      racing::set_racing_line(*m, control_car(p), racing::racing_section().defaults());
  ASSERT_TRUE(r.ok()) << r.error;
  ASSERT_TRUE(r.has_line);
  const std::vector<EnuPoint> line(m->racing_line().begin(), m->racing_line().end());
  const Drive d = drive(*m, line, centre);
  std::printf(
      "racing line: %zu points; to the line rms %.3f m, to the centre rms %.3f m max %.3f m\n",
      line.size(), d.to_line_rms_m, d.to_centre_rms_m, d.to_centre_max_m);
  EXPECT_TRUE(d.held);
  // The line's chords (5.5 m on 10 m bends) sit up to s^2 / 8R = 0.38 m inside the curve the
  // car drives through them: 0.5 m rms to the chords is following them.
  EXPECT_LT(d.to_line_rms_m, 0.5);
  // The line leaves the centre by up to 2 m in the bends (3 m of road less 1 m of car and margin).
  EXPECT_GT(d.to_centre_max_m, 1.5);
  EXPECT_GT(d.to_centre_rms_m, 2.0 * d.to_line_rms_m);
  // Inside the edges: 3 m less half the car (0.7 m).
  EXPECT_LT(d.to_centre_max_m, 3.0 - 0.7);
}

TEST(ControlRacingLineDrive, AMapWithoutALineIsDrivenOnItsWaypoints) {
  const std::vector<EnuPoint> centre = test::rounded_rectangle();
  auto m = test::record_route(centre);
  const Drive d = drive(*m, centre, centre);
  EXPECT_TRUE(d.held);
  EXPECT_LT(d.to_line_rms_m, 0.5);
}

}  // namespace
}  // namespace fsae::control
