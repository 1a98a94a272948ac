// A person at the wheel of SimWorld (issue 13 item 4), faster than real time: a whole lap of
// the paper loop at 5 m/s inside the track while the Arduino is told to steer full right and
// brake (and is not obeyed), the safety hardware still overriding, `driver off` braking to a
// standstill and handing back to the Arduino; and the `driver` control words' errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <utility>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "sim/world/sim_world.hpp"

namespace fsae::sim {
namespace {

namespace ll = drivers::lowlevel;
constexpr std::int64_t kMs = 1'000'000;

std::string parse_error(std::vector<std::string> words) {
  try {
    (void)parse_driver_command(words, 15.0);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(HumanDriverWords, OnAndOffParse) {
  const std::vector<std::string> on = {"driver", "on", "5"};
  const DriverCommand c = parse_driver_command(on, 15.0);
  EXPECT_TRUE(c.on);
  EXPECT_DOUBLE_EQ(c.speed_mps, 5.0);
  const std::vector<std::string> top = {"driver", "on", "15"};  // the limit itself
  EXPECT_DOUBLE_EQ(parse_driver_command(top, 15.0).speed_mps, 15.0);
  const std::vector<std::string> off = {"driver", "off"};
  EXPECT_FALSE(parse_driver_command(off, 15.0).on);
}

TEST(HumanDriverWords, BadWordsNameWhatWasWrong) {
  EXPECT_EQ(parse_error({"driver", "on", "-3"}),
            "driver: speed -3 m/s is out of range (0, 15] m/s");
  EXPECT_EQ(parse_error({"driver", "on", "0"}), "driver: speed 0 m/s is out of range (0, 15] m/s");
  EXPECT_EQ(parse_error({"driver", "on", "15.01"}),
            "driver: speed 15.01 m/s is out of range (0, 15] m/s");
  EXPECT_EQ(parse_error({"driver", "on", "x"}), "driver: speed 'x' is not a number (m/s)");
  EXPECT_EQ(parse_error({"driver", "on", "5x"}), "driver: speed '5x' is not a number (m/s)");
  EXPECT_EQ(parse_error({"driver", "on", "nan"}), "driver: speed 'nan' is not a number (m/s)");
  EXPECT_EQ(parse_error({"driver", "sideways"}),
            "driver: expected 'on SPEED_MPS' or 'off', got 'sideways'");
  EXPECT_EQ(parse_error({"driver", "on"}),
            "driver: expected 'driver on SPEED_MPS' (one speed in m/s)");
  EXPECT_EQ(parse_error({"driver", "on", "5", "6"}),
            "driver: expected 'driver on SPEED_MPS' (one speed in m/s)");
  EXPECT_EQ(parse_error({"driver", "off", "now"}), "driver: 'driver off' takes no argument");
  EXPECT_EQ(parse_error({"driver"}), "driver: expected 'driver on SPEED_MPS' or 'driver off'");
}

// The car with a live supervisor (relay closed, brake released, alive toggling at 50 Hz) and
// an Arduino host that keeps asking for full right lock and brake.
struct Car {
  explicit Car(const char* scenario = "paper-loop")
      : world(load_scenario(std::string("config/scenarios/") + scenario + ".toml"),
              safety_hardware_section().defaults(), false) {
    world.power_on(0);
  }
  void run_for(double seconds, const std::function<void()>& each_tick = {}) {
    const std::int64_t end = world.now_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (world.now_ns() < end) {
      const std::int64_t t = world.now_ns() + kMs;
      if (t % (20 * kMs) == 0) lines.alive_level = !lines.alive_level;
      world.set_supervisor_lines(lines);
      if (t % (50 * kMs) == 0 && t > 600 * kMs) {
        char buf[ll::kMaxFrameBytes];
        const auto r = ll::encode_frame({arduino_steer, 0, arduino_brake}, buf);
        world.receive(Device::lowlevel,
                      std::span(reinterpret_cast<const std::uint8_t*>(buf), r.size));
      }
      world.step_to(t);
      std::string out;
      world.take_output(Device::lowlevel, out);  // the Arduino keeps answering
      acks += static_cast<int>(std::count(out.begin(), out.end(), '\n'));
      if (each_tick) each_tick();
    }
  }
  [[nodiscard]] double speed() const { return world.truth_row().vx_mps; }
  SimWorld world;
  SupervisorLines lines{true, false, false, false};
  int arduino_steer = 127, arduino_brake = 200;  // full right lock (+127) and brake: not obeyed
  int acks = 0;
};

TEST(HumanDriver, DrivesAWholeLapAtFiveMetresASecondInsideTheTrack) {
  Car car;
  car.run_for(1.0);  // the Arduino boots
  const std::vector<std::string> on = {"driver", "on", "5"};
  car.world.driver_command(on);
  ASSERT_EQ(car.world.human_driver().phase(), DriverPhase::driving);
  const Track& track = car.world.scenario().track;
  const double half_width_m = 3.0;  // paper-loop: width_m = 6 (written again here)
  double distance_m = 0, max_offset_m = 0, sum_speed = 0, lap_s = 0;
  int samples = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  const std::int64_t t0 = car.world.now_ns();
  car.run_for(60.0, [&] {
    if (distance_m >= track.length_m()) return;
    const auto& s = car.world.vehicle().state();
    const TrackWhere w = track.locate(s.x_m, s.y_m);
    distance_m += std::hypot(s.vx_mps, s.vy_mps) * 1e-3;
    max_offset_m = std::max(max_offset_m, std::abs(w.offset_m));
    if (car.world.now_ns() - t0 > 10'000 * kMs) {  // speed from 10 s on, past the start
      sum_speed += s.vx_mps;
      ++samples;
    }
    lap_s = static_cast<double>(car.world.now_ns() - t0) * 1e-9;
  });
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double mean_mps = sum_speed / std::max(samples, 1);
  std::printf(
      "human driver, paper-loop at 5 m/s: lap %.1f m in %.1f s, mean %.2f m/s, true max "
      "|offset| %.2f m (half width %.1f m); 60 s simulated in %.2f s of wall time\n",
      distance_m, lap_s, mean_mps, max_offset_m, half_width_m, wall_s);
  EXPECT_GE(distance_m, track.length_m());  // a whole lap within the minute
  EXPECT_LT(max_offset_m, half_width_m);
  EXPECT_NEAR(mean_mps, 5.0, 0.5);
  EXPECT_GT(car.acks, 500);  // the Arduino answered all along
  EXPECT_TRUE(car.world.truth_row().human_driver);

  // `driver off`: braked to a standstill on the track, then the Arduino is obeyed again.
  const std::vector<std::string> off = {"driver", "off"};
  car.world.driver_command(off);
  EXPECT_EQ(car.world.human_driver().phase(), DriverPhase::stopping);
  car.run_for(5.0);
  EXPECT_EQ(car.world.human_driver().phase(), DriverPhase::away);
  EXPECT_FALSE(car.world.truth_row().human_driver);
  EXPECT_EQ(car.speed(), 0.0);
  const auto& s = car.world.vehicle().state();
  EXPECT_LT(std::abs(track.locate(s.x_m, s.y_m).offset_m), half_width_m);
  // Handed back: the Arduino's full-right target (+ left is positive) now steers the wheels.
  EXPECT_LT(car.world.truth_row().steer_rad, -0.8 * car.world.scenario().vehicle.steer_lock_rad);
}

TEST(HumanDriver, TheSafetyHardwareStillApplies) {
  Car car;
  car.lines.trip_relay_closed = false;  // no drive power
  car.run_for(1.0);
  car.world.driver_on(5.0);
  car.run_for(5.0);
  EXPECT_EQ(car.speed(), 0.0);  // no propulsion whatever the person does
  car.lines.trip_relay_closed = true;
  car.run_for(5.0);
  EXPECT_GT(car.speed(), 3.0);
  car.lines.brake_requested = true;  // the supervisor drops the brake release
  car.run_for(5.0);
  EXPECT_EQ(car.speed(), 0.0);
  EXPECT_TRUE(car.world.truth_row().brake_applied);
  EXPECT_TRUE(car.world.human_driver().at_wheel());  // the person is still there
}

TEST(HumanDriver, SeededNoiseRepeatsAndWanders) {
  const auto end_pose = [](std::uint64_t seed_offset) {
    Scenario s = load_scenario("config/scenarios/paper-loop.toml");
    s.seed += seed_offset;
    SimWorld world(s, safety_hardware_section().defaults(), false);
    world.power_on(0);
    SupervisorLines lines{true, false, false, false};
    world.driver_on(5.0);
    for (std::int64_t t = kMs; t <= 20'000 * kMs; t += kMs) {
      if (t % (20 * kMs) == 0) lines.alive_level = !lines.alive_level;
      world.set_supervisor_lines(lines);
      world.step_to(t);
    }
    return std::make_pair(world.vehicle().state().x_m, world.vehicle().state().y_m);
  };
  const auto a = end_pose(0), b = end_pose(0), c = end_pose(7);
  EXPECT_EQ(a, b);  // the scenario's seed reproduces the person exactly
  EXPECT_NE(a, c);  // another seed, another wander
}

TEST(HumanDriver, RefusedWithoutATrackOrOutOfRange) {
  Car car;
  EXPECT_THROW(car.world.driver_on(-3), std::invalid_argument);
  EXPECT_THROW(car.world.driver_on(100), std::invalid_argument);
  EXPECT_FALSE(car.world.human_driver().at_wheel());
  const std::vector<std::string> bad = {"driver", "sideways"};
  EXPECT_THROW(car.world.driver_command(bad), std::invalid_argument);
  Scenario bare = load_scenario("config/scenarios/paper-loop.toml");
  bare.track = Track();
  SimWorld world(bare, safety_hardware_section().defaults(), false);
  try {
    world.driver_on(5);
    FAIL() << "drove without a track";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "driver: scenario 'paper-loop' has no track to drive");
  }
}

TEST(HumanDriver, StopsAtTheEndOfAnOpenTrack) {
  Car car("grass-road");
  car.run_for(1.0);
  car.world.driver_on(8.0);
  const Track& track = car.world.scenario().track;
  car.run_for(track.length_m() / 8.0 + 20.0);
  EXPECT_FALSE(car.world.human_driver().at_wheel());  // stopped and let go
  EXPECT_EQ(car.speed(), 0.0);
  const auto& s = car.world.vehicle().state();
  const TrackWhere w = track.locate(s.x_m, s.y_m);
  EXPECT_LT(std::abs(w.offset_m), w.half_width_m);
  EXPECT_LE(w.station_m, track.length_m());
}

}  // namespace
}  // namespace fsae::sim
