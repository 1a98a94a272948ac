// The control cycle driving the simulated car in-process (tests/car/sim_cycle.hpp): the
// simulator's devices decoded by our parsers, adapted, fused and controlled by one
// ControlCycle::step every 10 ms, its raw command to the simulated Arduino. A map of the track's
// centre line is loaded as an operator would, the run is started with set_mode autonomous and
// one lap, and the lap is checked against the simulator's truth. The map is the truth here (not
// a recording that shares the GPS's error), so the GPS is the RTK profile and the bound the
// benchmark's RTK target.
#include <gtest/gtest.h>

#include <cmath>

#include "control/control_step.hpp"
#include "control/map/geo.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/car/sim_cycle.hpp"

namespace fsae::car::test {
namespace {

// The scenario's centre line as a map, a waypoint every 5.5 m, datum the scenario's.
msg::Map centre_line_map(const sim::Scenario& s, double spacing_m) {
  msg::Map m{};
  m.has_datum = true;
  m.datum = {s.datum_lat_deg, s.datum_lon_deg, s.datum_alt_m};
  m.closed = s.track.closed();
  const double end_m = s.track.length_m() - (m.closed ? spacing_m / 2 : 0.0);
  for (double st = 0; st <= end_m && m.waypoint_count < m.waypoints.size(); st += spacing_m) {
    double e = 0, n = 0, h = 0;
    s.track.pose_at(st, e, n, h);
    m.waypoints[m.waypoint_count++] = {{e, n}, 0.0};
  }
  return m;
}

TEST(CarClosedLoop, TheCycleDrivesALapOfThePaperLoopWithRtkAndStopsOnTheBrake) {
  sim::Scenario scenario = sim::load_scenario("config/scenarios/paper-loop.toml");
  scenario.gps = sim::rtk_gps_profile();
  SimCycle sc(scenario, {{0, 0}}, default_cycle_config(), /*with_lidar=*/false);
  sc.ghost_drives = false;  // the cycle's command drives from the start (brake held in idle)
  const msg::Map map = centre_line_map(scenario, 5.5);
  bool loaded = false, asked = false, refused = false;
  std::uint32_t laps = 0;
  double sum2 = 0, worst = 0, top_speed = 0;
  std::size_t n = 0;
  bool both = false, held_after = false, stamped = true;
  sc.after_step = [&](std::int64_t t, const CycleOutputs& out) {
    for (std::size_t i = 0; i < out.reply_count; ++i) refused |= out.replies[i].refusal != 0;
    if (out.command.throttle_cmd > 0 && out.command.brake_cmd > 0) both = true;
    const msg::VehicleState& v = out.state;
    if (!loaded && !v.estimate_stale && t > 5'000'000'000) {
      loaded = sc.cycle().offer_map_blocking(map, 1).empty();
    } else if (loaded && !asked && v.waypoints == map.waypoint_count) {
      sc.send(sc.set_mode(msg::CarMode::autonomous, 1));
      asked = true;
    }
    if (v.control_mode == static_cast<std::uint8_t>(control::ControlMode::following)) {
      const sim::VehicleState& s = sc.drive().world().vehicle().state();
      const double d = std::fabs(scenario.track.locate(s.x_m, s.y_m).offset_m);
      sum2 += d * d, ++n, worst = std::max(worst, d);
      top_speed = std::max(top_speed, std::hypot(s.vx_mps, s.vy_mps));
      stamped = stamped && out.command.imu_read_ns > 0 && out.command.gps_read_ns > 0 &&
                out.command.imu_read_ns <= t && out.command.gps_read_ns <= t;
    }
    laps = std::max(laps, v.laps);
    held_after = laps >= 1 &&
                 v.control_mode == static_cast<std::uint8_t>(control::ControlMode::holding);
  };
  const double limit_s = 20.0 + scenario.track.length_m() / 2.0;
  sc.run_until(static_cast<std::int64_t>(limit_s * 1e9));
  ASSERT_TRUE(loaded);
  ASSERT_TRUE(asked);
  EXPECT_FALSE(refused);
  EXPECT_GE(laps, 1U) << "the lap is counted";
  EXPECT_TRUE(held_after) << "stopped on the brake after the commanded lap";
  EXPECT_FALSE(both) << "never throttle and brake together";
  EXPECT_TRUE(stamped) << "each command names the IMU sample and fix it used";
  ASSERT_GT(n, 1000U);
  const double rms = std::sqrt(sum2 / static_cast<double>(n));
  std::printf("paper loop, RTK GPS: true offset from the centre line RMS %.3f m, max %.2f m, "
              "top speed %.1f m/s\n", rms, worst, top_speed);
  // fsae-bench-drive's RTK target (true cross-track RMS <= 0.10 m); its figure on this loop is
  // 0.04-0.05 m (2026-12-20), against a recorded path.
  EXPECT_LT(rms, 0.10);
  EXPECT_LT(worst, 0.5);
  const sim::VehicleState& s = sc.drive().world().vehicle().state();
  EXPECT_LT(std::hypot(s.vx_mps, s.vy_mps), 0.1) << "at rest at the end";
}

}  // namespace
}  // namespace fsae::car::test
