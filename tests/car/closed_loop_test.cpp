// The control cycle driving the simulated car in-process (tests/car/sim_cycle.hpp): the
// simulator's devices decoded by our parsers, adapted, fused and controlled by one
// ControlCycle::step every 10 ms, its raw command to the simulated Arduino. A map of the track's
// centre line is loaded as an operator would, the run is started with set_mode autonomous and
// one lap, and the lap is checked against the simulator's truth. The map is the truth here (not
// a recording that shares the GPS's error), so the GPS is the RTK profile and the bound the
// benchmark's RTK target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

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
    held_after =
        laps >= 1 && v.control_mode == static_cast<std::uint8_t>(control::ControlMode::holding);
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
  std::printf(
      "paper loop, RTK GPS: true offset from the centre line RMS %.3f m, max %.2f m, "
      "top speed %.1f m/s\n",
      rms, worst, top_speed);
  // fsae-bench-drive's RTK target (true cross-track RMS <= 0.10 m); its figure on this loop is
  // 0.04-0.05 m (2026-12-20), against a recorded path.
  EXPECT_LT(rms, 0.10);
  EXPECT_LT(worst, 0.5);
  const sim::VehicleState& s = sc.drive().world().vehicle().state();
  EXPECT_LT(std::hypot(s.vx_mps, s.vy_mps), 0.1) << "at rest at the end";
}

// A road recorded with the lidar: each waypoint carries the road edges the lidar saw where it
// lies, from some 18 m before the car got there (issue 17 item 2: the corridor of the map's
// racing line). The ghost drives the
// kerbed street (8 m, 6 m from 80 m to 120 m, a car parked against the right kerb at 50 m) at
// 6 m/s; the two edges of a waypoint add up to the road's width there wherever the car was on
// it. (The paper loop's edges are painted lines, which the lidar cannot see: its recordings
// have no edges and keep today's centre line.)
TEST(CarClosedLoop, ARoadRecordedWithTheLidarCarriesTheRoadEdgesOnItsWaypoints) {
  sim::Scenario scenario = sim::load_scenario("config/scenarios/curb-road.toml");
  scenario.gps = sim::rtk_gps_profile();
  SimCycle sc(scenario, {{0, 0}, {2.0, 6.0}}, default_cycle_config(), /*with_lidar=*/true);
  bool asked = false, started = false, done = false;
  double driven_m = 0, last_e = 0, last_n = 0;
  std::unique_ptr<msg::Map> recorded;
  sc.after_step = [&](std::int64_t t, const CycleOutputs& out) {
    if (out.recording_ready && !recorded) {
      recorded = std::make_unique<msg::Map>(sc.cycle().recorded_map());
      sc.cycle().release_recording();
    }
    const msg::VehicleState& v = out.state;
    if (!asked && t >= 4'000'000'000) {
      sc.send(sc.set_mode(msg::CarMode::record));
      asked = true;
    }
    if (done || v.car_mode != static_cast<std::uint8_t>(msg::CarMode::record) || v.estimate_stale ||
        v.waypoints == 0) {
      if (!started) asked = asked && t < 6'000'000'000;  // refused early: ask again
      return;
    }
    if (started) driven_m += std::hypot(v.east_m - last_e, v.north_m - last_n);
    started = true;
    last_e = v.east_m, last_n = v.north_m;
    if (driven_m >= 0.9 * scenario.track.length_m()) {
      done = true;
      sc.ghost_brake = true;
      sc.send(sc.command(msg::OperatorCommandKind::save_recording));
    }
  };
  for (double t_s = 0.5; t_s < 60.0 && !recorded; t_s += 0.5) {
    sc.run_until(static_cast<std::int64_t>(t_s * 1e9));
  }
  ASSERT_TRUE(recorded) << "the lap was recorded and saved";
  const msg::Map& m = *recorded;
  ASSERT_GE(m.waypoint_count, 20U);
  std::size_t both = 0, true_width = 0, narrow = 0;
  for (std::size_t i = 0; i < m.waypoint_count; ++i) {
    const msg::Waypoint& w = m.waypoints[i];
    // The narrow part's waypoints (82-112 m north: their 5.5 m segments lie in it) have its
    // 3 m each side, seen some 18 m before the car got there (beside the car it was 4 m).
    if (w.pos.north_m > 82.0 && w.pos.north_m < 112.0) {
      ++narrow;
      EXPECT_NEAR(w.left_edge_m, 3.0, 0.15) << "waypoint " << i;
      EXPECT_NEAR(w.right_edge_m, 3.0, 0.15) << "waypoint " << i;
    }
    if (!(w.left_edge_m > 0 && w.right_edge_m > 0)) continue;
    ++both;
    // The recording's datum is the first fix, within centimetres of the scenario's origin (RTK).
    const sim::TrackWhere at = scenario.track.locate(w.pos.east_m, w.pos.north_m);
    const sim::TrackPoint& p = scenario.track.points()[at.segment];
    if (std::fabs(w.left_edge_m + w.right_edge_m - (p.left_m + p.right_m)) < 0.5) ++true_width;
  }
  std::printf("recorded %zu waypoints: %zu with both edges, %zu within 0.5 m of the road's width\n",
              static_cast<std::size_t>(m.waypoint_count), both, true_width);
  EXPECT_GE(narrow, 5U);
  // The first waypoints are behind where the lidar first looked (an open road: nothing sees
  // them later), and the parked car hides the right kerb where it stands.
  EXPECT_GE(static_cast<double>(both), 0.8 * static_cast<double>(m.waypoint_count));
  // The edges change where the road does, within a segment of it: those waypoints and the
  // parked car's miss the road's width.
  EXPECT_GE(static_cast<double>(true_width), 0.7 * static_cast<double>(m.waypoint_count));
}

// What fsae-replay depends on: the inputs one cycle consumed, fed in the same order and times
// to a fresh cycle of the same configuration, give every cycle's command and state bit for
// bit. With the lidar, so the road edges, objects and fence posts are in it too.
TEST(CarClosedLoop, ARecordedRunReplaysBitForBit) {
  sim::Scenario scenario = sim::load_scenario("config/scenarios/paper-loop.toml");
  scenario.gps = sim::rtk_gps_profile();
  SimCycle sc(scenario, {{0, 0}}, default_cycle_config(), /*with_lidar=*/true);
  sc.ghost_drives = false;
  const msg::Map map = centre_line_map(scenario, 5.5);
  struct Recorded {
    std::int64_t now_ns;
    bool offer_before;
    std::vector<drivers::nmea::GpsEpoch> gps;
    std::vector<drivers::xsens::XsensData> imu;
    std::vector<drivers::ibeo::IbeoScan> scans;
    std::vector<drivers::ibeo::IbeoObjectList> objects;
    std::vector<drivers::lowlevel::Status> status;
    std::vector<msg::OperatorCommand> commands;
    SafetyInput safety;
    std::array<msg::DeviceHealth, msg::kDeviceCount> links;
    CycleOutputs out;
  };
  std::vector<Recorded> run;
  run.reserve(2000);
  bool offer_next = false, offered = false, asked = false;
  sc.before_step = [&](std::int64_t t, const CycleInputs& in) {
    run.push_back({t,
                   offer_next,
                   {in.gps.begin(), in.gps.end()},
                   {in.imu.begin(), in.imu.end()},
                   {in.scans.begin(), in.scans.end()},
                   {in.objects.begin(), in.objects.end()},
                   {in.lowlevel_status.begin(), in.lowlevel_status.end()},
                   {in.commands.begin(), in.commands.end()},
                   in.safety,
                   in.links,
                   {}});
    offer_next = false;
  };
  sc.after_step = [&](std::int64_t t, const CycleOutputs& out) {
    run.back().out = out;
    if (!offered && !out.state.estimate_stale && t > 5'000'000'000) {
      offered = sc.cycle().offer_map_blocking(map, 1).empty();
      offer_next = offered;  // the map goes in before the next step, in the replay too
    } else if (offered && !asked && out.state.waypoints == map.waypoint_count) {
      sc.send(sc.set_mode(msg::CarMode::autonomous, 1));
      asked = true;
    }
  };
  sc.run_until(20'000'000'000);
  ASSERT_TRUE(asked);
  ASSERT_GT(sc.cycle().scans_processed(), 100U);

  // Replays the run; `nudged_cycle` gets one IMU sample's yaw rate changed by 1e-9 rad/s (the
  // check that a comparison of these outputs can fail at all). Returns the cycles that differ.
  const auto replay = [&](std::size_t nudged_cycle) {
    ControlCycle cycle(sc.config());
    CycleOutputs out;
    std::size_t differing = 0;
    for (std::size_t k = 0; k < run.size(); ++k) {
      const Recorded& r = run[k];
      if (r.offer_before) {
        EXPECT_EQ(cycle.offer_map_blocking(map, 1), "");
      }
      std::vector<drivers::xsens::XsensData> imu = r.imu;
      if (k == nudged_cycle && !imu.empty()) imu[0].gyro_radps[2] += 1e-9;
      CycleInputs in;
      in.gps = r.gps, in.imu = imu, in.scans = r.scans, in.objects = r.objects;
      in.lowlevel_status = r.status, in.commands = r.commands;
      in.safety = r.safety, in.links = r.links;
      cycle.step(r.now_ns, in, out);
      const bool same = std::memcmp(&out.command, &r.out.command, sizeof out.command) == 0 &&
                        std::memcmp(&out.state, &r.out.state, sizeof out.state) == 0 &&
                        out.reply_count == r.out.reply_count &&
                        out.emergency_code == r.out.emergency_code;
      if (!same) ++differing;
    }
    return differing;
  };
  EXPECT_EQ(replay(run.size()), 0U) << "of " << run.size() << " cycles";
  EXPECT_GT(replay(run.size() / 2), 0U) << "a nudged sample must show";
  EXPECT_GT(run.back().out.state.laps + run.back().out.state.next_waypoint, 0U) << "it drove";
}

}  // namespace
}  // namespace fsae::car::test
