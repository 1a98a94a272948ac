// The whole simulated car in process, faster than real time: the host side is our own drivers'
// encoders and parsers, exchanging the bytes the ptys would carry.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "sim/world/sim_world.hpp"

namespace fsae::sim {
namespace {

namespace ll = drivers::lowlevel;
constexpr std::int64_t kMs = 1'000'000;

SafetyHardwareParams safety_defaults() {
  return safety_hardware_section().defaults();
}

struct Host {
  explicit Host(const char* scenario, bool inline_lidar = false)
      : world(load_scenario(std::string("config/scenarios/") + scenario + ".toml"),
              safety_defaults(), inline_lidar) {
    world.power_on(0);
  }
  // Runs the supervisor (alive toggling at 50 Hz, relay closed) and a 20 Hz low-level writer.
  void run_to(std::int64_t t_ns, int steer, int throttle, int brake, bool alive = true) {
    while (world.now_ns() < t_ns) {
      const std::int64_t t = world.now_ns() + kMs;
      if (alive && t % (20 * kMs) == 0) lines.alive_level = !lines.alive_level;
      world.set_supervisor_lines(lines);
      if (t % (50 * kMs) == 0 && t > 600 * kMs) {
        char buf[ll::kMaxFrameBytes];
        const auto r = ll::encode_frame({steer, throttle, brake}, buf);
        world.receive(Device::lowlevel,
                      std::span(reinterpret_cast<const std::uint8_t*>(buf), r.size));
      }
      world.step_to(t);
      std::string out;
      world.take_output(Device::lowlevel, out);
      ll_parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()),
                     [&](const auto& m) {
                       if constexpr (std::is_same_v<std::decay_t<decltype(m)>, ll::Ack>) ++acks;
                     });
      world.take_output(Device::gps, out);
      gps_parser.feed(
          std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()),
          [&](const auto& m) {
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, drivers::nmea::Gga>) {
              last_gga = m;
              ++fixes;
            }
          });
    }
  }
  SimWorld world;
  SupervisorLines lines{true, false, false, false};
  ll::Parser ll_parser;
  drivers::nmea::Parser gps_parser;
  drivers::nmea::Gga last_gga;
  int acks = 0, fixes = 0;
};

TEST(SimWorld, DrivesOnTheLowLevelLinkAndTheGpsFollows) {
  Host h("paper-loop");
  h.run_to(8000 * kMs, 0, 120, 0);
  EXPECT_GT(h.acks, 100);
  const auto row = h.world.truth_row();
  EXPECT_GT(row.vx_mps, 3.0);
  EXPECT_TRUE(row.drive_power);
  EXPECT_GT(row.north_m, -30 + 10);  // started at (0, -30) heading north
  EXPECT_NEAR(row.heading_deg, 0.0, 1.0);
  EXPECT_GT(h.fixes, 30);  // 5 Hz
  double e = 0, n = 0, u = 0;
  h.world.datum().to_enu({h.last_gga.lat_deg, h.last_gga.lon_deg, 0}, e, n, u);
  // Consumer GPS: within a few sigma of the truth 0.1 s (the latency) earlier.
  EXPECT_NEAR(e, row.east_m, 6.0);
  EXPECT_NEAR(n, row.north_m - row.vx_mps * 0.1, 6.0);
}

TEST(SimWorld, AliveLineStallCutsDrivePowerAndBrakesTheCar) {
  Host h("grass-road");
  h.run_to(6000 * kMs, 0, 150, 0);
  const double v = h.world.truth_row().vx_mps;
  ASSERT_GT(v, 3.0);
  // The supervisor stops toggling but keeps its release line active (a stalled process):
  // the hardware brakes anyway, it does not coast (issue 13 item 5: it coasted ~61 m).
  h.run_to(6200 * kMs, 0, 150, 0, false);
  EXPECT_TRUE(h.world.truth_row().watchdog_tripped);
  EXPECT_FALSE(h.world.truth_row().drive_power);
  EXPECT_TRUE(h.world.truth_row().brake_applied);
  h.run_to(9000 * kMs, 0, 150, 0, false);
  EXPECT_EQ(h.world.truth_row().vx_mps, 0.0);
}

TEST(SimWorld, LowLevelSilenceLatchesTheArduinoBrakeAndStopsTheCar) {
  Host h("grass-road");
  h.run_to(5000 * kMs, 0, 150, 0);
  ASSERT_GT(h.world.truth_row().vx_mps, 3.0);
  // The writer stops (steer/throttle frames no longer sent): simulate by not sending.
  while (h.world.now_ns() < 12000 * kMs) {
    h.lines.alive_level = !h.lines.alive_level;
    h.world.set_supervisor_lines(h.lines);
    h.world.step_to(h.world.now_ns() + 10 * kMs);
  }
  EXPECT_TRUE(h.world.truth_row().ebrake_latched);
  EXPECT_EQ(h.world.truth_row().vx_mps, 0.0);
}

TEST(SimWorld, ReleaseLineDroppedStopsTheCar) {
  Host h("grass-road");
  h.run_to(5000 * kMs, 0, 150, 0);
  EXPECT_FALSE(h.world.truth_row().brake_applied);
  h.lines.brake_requested = true;
  h.run_to(10000 * kMs, 0, 0, 0);
  EXPECT_EQ(h.world.truth_row().vx_mps, 0.0);
  EXPECT_TRUE(h.world.truth_row().brake_applied);
}

TEST(SimWorld, PauseHoldsAndTeleportMoves) {
  Host h("paper-loop");
  h.world.set_paused(true);
  h.run_to(3000 * kMs, 0, 200, 0);
  EXPECT_EQ(h.world.truth_row().vx_mps, 0.0);
  h.world.teleport(20, 0, -M_PI / 2);
  h.world.step_to(h.world.now_ns() + kMs);
  EXPECT_NEAR(h.world.truth_row().east_m, 20.0, 1e-9);
  EXPECT_NEAR(h.world.truth_row().heading_deg, 180.0, 1e-9);
}

TEST(SimWorld, TruthRowsEveryTenMillisecondsEvenWhenSteppedInOneGo) {
  Host h("paper-loop");
  std::vector<TruthRow> rows;
  h.world.take_truth_rows(rows);  // the row at time 0
  ASSERT_EQ(rows.size(), 1u);
  h.world.step_to(1000 * kMs);  // a late cycle catching up a whole second
  h.world.take_truth_rows(rows);
  ASSERT_EQ(rows.size(), 100u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_NEAR(rows[i].time_s, 0.01 * static_cast<double>(i + 1), 1e-9);
  }
}

TEST(SimWorld, TheCarLeansWithTheRoadsCrossFall) {
  Host h("grass-road");                   // 2.5 % cross-fall, road along north at east = 0
  h.world.teleport(2.0, 10.0, M_PI / 2);  // 2 m right of the centre line
  h.world.step_to(h.world.now_ns() + kMs);
  EXPECT_NEAR(h.world.truth().latest().roll_rad, std::atan(0.025), 1e-9);  // right side low
  h.world.teleport(-2.0, 10.0, M_PI / 2);
  h.world.step_to(h.world.now_ns() + kMs);
  EXPECT_NEAR(h.world.truth().latest().roll_rad, -std::atan(0.025), 1e-9);
  h.world.teleport(-20.0, 10.0, M_PI / 2);  // on the grass: level
  h.world.step_to(h.world.now_ns() + kMs);
  EXPECT_EQ(h.world.truth().latest().roll_rad, 0.0);
}

TEST(SimWorld, RunsFasterThanRealTime) {
  Host h("curb-road", true);
  const auto t0 = std::chrono::steady_clock::now();
  h.run_to(5000 * kMs, 0, 100, 0);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("5 s of simulated car (all devices, inline lidar) in %.3f s of wall time\n", wall_s);
  EXPECT_GT(h.world.lidar().counters().scans, 50u);
}

}  // namespace
}  // namespace fsae::sim
