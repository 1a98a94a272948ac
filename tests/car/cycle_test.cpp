// ControlCycle on a scripted car: modes change only on commands and every command is answered
// (refusals with their reason and a text naming it), manual drive goes stale into the brake,
// the watchdog gates throttle and steering, a degraded device and a car off its route stop it,
// two cycles fed the same inputs agree bit for bit, and step() never touches the heap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "car/cycle/control_cycle.hpp"
#include "control/control_step.hpp"
#include "tests/car/cycle_harness.hpp"

namespace fsae::car::test {
namespace {

using msg::CarMode;
using msg::OperatorCommandKind;
using msg::Refusal;

// The one reply a step gave, checked for its refusal; its text is returned.
std::string only_reply(const CycleOutputs& out, Refusal want) {
  EXPECT_EQ(out.reply_count, 1U);
  if (out.reply_count == 0) return "";
  EXPECT_EQ(out.replies[0].refusal, static_cast<std::uint8_t>(want)) << out.replies[0].text;
  return out.replies[0].text;
}

// The supervision tests' set-up: `map` loaded as the operator and the map thread load it, then
// an autonomous run started on it.
void start_autonomous_on(ScriptedCar& car, const msg::Map& map, std::uint16_t laps = 0) {
  (void)car.step({car.command(OperatorCommandKind::load_map)});
  ASSERT_EQ(car.cycle.offer_map_blocking(map, 1), "");
  (void)car.step();
  only_reply(car.step({car.set_mode(CarMode::autonomous, laps)}), Refusal::accepted);
}

TEST(ControlCycle, MalformedCommandsAreRefusedWithTheFieldNamed) {
  ScriptedCar car;
  msg::OperatorCommand v = car.set_mode(CarMode::manual);
  v.version = 9;
  EXPECT_NE(only_reply(car.step({v}), Refusal::bad_version).find("version 9"), std::string::npos);
  msg::OperatorCommand k = car.set_mode(CarMode::manual);
  k.kind = 17;
  EXPECT_NE(only_reply(car.step({k}), Refusal::bad_field).find("kind 17"), std::string::npos);
  msg::OperatorCommand m = car.set_mode(CarMode::manual);
  m.mode = 9;
  EXPECT_NE(only_reply(car.step({m}), Refusal::bad_field).find("mode 9"), std::string::npos);
  msg::OperatorCommand slot = car.command(OperatorCommandKind::load_map);
  slot.map_slot = 2;
  EXPECT_NE(only_reply(car.step({slot}), Refusal::bad_field).find("map_slot"), std::string::npos);
  for (const auto& [cmd, field] : {std::pair{car.manual(1.5f, 0, 0), "steering"},
                                   std::pair{car.manual(0, -0.1f, 0), "throttle"},
                                   std::pair{car.manual(0, 0, NAN), "brake"}}) {
    EXPECT_NE(only_reply(car.step({cmd}), Refusal::bad_field).find(field), std::string::npos);
  }
  EXPECT_EQ(car.out.state.car_mode, static_cast<std::uint8_t>(CarMode::idle)) << "nothing acted";
}

TEST(ControlCycle, ModesChangeOnlyOnCommandsAndEachRefusalSaysWhy) {
  ScriptedCar car;
  // Nothing fused yet: neither record nor autonomous can start.
  EXPECT_EQ(only_reply(car.step({car.set_mode(CarMode::record)}), Refusal::estimate_not_ready),
            "estimate not initialised");
  EXPECT_EQ(only_reply(car.step({car.set_mode(CarMode::autonomous)}), Refusal::no_map),
            "no map loaded");
  EXPECT_EQ(only_reply(car.step({car.command(OperatorCommandKind::save_recording)}),
                       Refusal::nothing_recorded),
            "not recording");
  EXPECT_NE(only_reply(car.step({car.manual(0, 0.2f, 0)}), Refusal::not_in_this_mode)
                .find("manual mode only"),
            std::string::npos);
  ASSERT_TRUE(car.settle());
  only_reply(car.step({car.set_mode(CarMode::manual)}), Refusal::accepted);
  EXPECT_EQ(car.out.replies[0].mode, static_cast<std::uint8_t>(CarMode::manual));
  EXPECT_NE(only_reply(car.step({car.set_mode(CarMode::record)}), Refusal::not_in_this_mode)
                .find("from idle or stopped only"),
            std::string::npos);
  msg::OperatorCommand load = car.command(OperatorCommandKind::load_map);
  EXPECT_NE(only_reply(car.step({load}), Refusal::not_in_this_mode).find("not in manual"),
            std::string::npos);
  for (int i = 0; i < 100; ++i) car.step();  // a second without commands: the mode stays
  EXPECT_EQ(car.out.state.car_mode, static_cast<std::uint8_t>(CarMode::manual));
  only_reply(car.step({car.set_mode(CarMode::stopped)}), Refusal::accepted);
  EXPECT_EQ(car.out.state.car_mode, static_cast<std::uint8_t>(CarMode::stopped));
  // Several commands in one cycle: one reply each, in order, with their own seq. The recording
  // starts in the step after record is accepted, so a save in the same cycle has nothing.
  const CycleOutputs& out = car.step({car.set_mode(CarMode::idle), car.set_mode(CarMode::record),
                                      car.command(OperatorCommandKind::save_recording)});
  ASSERT_EQ(out.reply_count, 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out.replies[i].seq, car.sent[car.sent.size() - 3 + i].seq);
  }
  EXPECT_EQ(out.replies[0].refusal, 0);
  EXPECT_EQ(out.replies[1].refusal, 0);
  EXPECT_EQ(out.replies[2].refusal, static_cast<std::uint8_t>(Refusal::nothing_recorded));
  EXPECT_FALSE(out.recording_ready);
  EXPECT_EQ(out.state.car_mode, static_cast<std::uint8_t>(CarMode::idle));
  // Recorded for a while, then saved: the map is handed over until released.
  only_reply(car.step({car.set_mode(CarMode::record)}), Refusal::accepted);
  for (int i = 0; i < 10; ++i) car.step();
  only_reply(car.step({car.command(OperatorCommandKind::save_recording)}), Refusal::accepted);
  EXPECT_TRUE(car.out.recording_ready);
  EXPECT_EQ(only_reply(car.step({car.set_mode(CarMode::record)}), Refusal::busy),
            "the last recording is not saved yet");
  car.cycle.release_recording();
  only_reply(car.step({car.set_mode(CarMode::record)}), Refusal::accepted);
}

TEST(ControlCycle, AMapIsRequestedOfferedAndSwappedInOrRefusedKeepingThePrevious) {
  ScriptedCar car;
  ASSERT_TRUE(car.settle());
  msg::OperatorCommand load = car.command(OperatorCommandKind::load_map);
  load.map_slot = 1;
  load.map_generation = 7;
  const CycleOutputs& asked = car.step({load});
  EXPECT_EQ(asked.reply_count, 0U) << "answered when the map is offered";
  EXPECT_EQ(asked.map_request_slot, 1);
  EXPECT_EQ(asked.map_request_generation, 7U);
  EXPECT_EQ(car.cycle.offer_map_blocking(ScriptedCar::straight_map(), 7), "");
  EXPECT_NE(only_reply(car.step(), Refusal::accepted).find("41 waypoints"), std::string::npos);
  EXPECT_EQ(car.out.state.map_generation, 7U);
  EXPECT_EQ(car.out.state.waypoints, 41U);
  // A map that fails validation: refused, named, and the previous one kept.
  msg::Map bad = ScriptedCar::straight_map();
  bad.waypoints[3].pos.east_m = NAN;
  load.map_generation = 8;
  (void)car.step({load});
  const std::string why = car.cycle.offer_map_blocking(bad, 8);
  EXPECT_NE(why.find("waypoint 3"), std::string::npos) << why;
  EXPECT_NE(only_reply(car.step(), Refusal::map_invalid).find("waypoint 3"), std::string::npos);
  EXPECT_EQ(car.out.state.map_generation, 7U);
  EXPECT_EQ(car.out.state.waypoints, 41U);
}

TEST(ControlCycle, ManualDriveIsRateLimitedAndBrakesWhenTheCommandIsStale) {
  ScriptedCar car;
  const std::int64_t max_age_ns = 250'000'000;  // [car.cycle] manual_command_max_age_s default
  ASSERT_TRUE(car.settle());
  only_reply(car.step({car.set_mode(CarMode::manual)}), Refusal::accepted);
  msg::OperatorCommand drive = car.manual(1.0f, 1.0f, 0);
  drive.sent_ns = car.now_ns + 10'000'000;
  car.step({drive});
  // One 10 ms step at 2 /s of steering and 1 /s of throttle: 0.02 and 0.01 of full scale.
  EXPECT_EQ(car.out.command.steer_cmd, 3);     // 0.02 x 127 = 2.54
  EXPECT_EQ(car.out.command.throttle_cmd, 3);  // 0.01 x 255 = 2.55
  EXPECT_EQ(car.out.command.brake_cmd, 0);
  while (car.now_ns + 10'000'000 - drive.sent_ns <= max_age_ns) car.step();
  EXPECT_EQ(car.now_ns - drive.sent_ns, max_age_ns) << "the last step just under the limit";
  EXPECT_GT(car.out.command.throttle_cmd, 3);
  EXPECT_EQ(car.out.command.brake_cmd, 0);
  car.step();  // 10 ms over
  EXPECT_EQ(car.out.command.throttle_cmd, 0);
  EXPECT_GT(car.out.command.brake_cmd, 0);
  // A brake applies at once, with no throttle.
  car.step({car.manual(0, 1.0f, 0.5f)});
  EXPECT_EQ(car.out.command.brake_cmd, 128);
  EXPECT_EQ(car.out.command.throttle_cmd, 0);
}

TEST(ControlCycle, ThrottleAndSteeringAreGatedOnAFreshDrivingWatchdog) {
  ScriptedCar car;
  const std::int64_t max_age_ns = 100'000'000;  // watchdog_status_max_age_s default
  ASSERT_TRUE(car.settle());
  only_reply(car.step({car.set_mode(CarMode::manual)}), Refusal::accepted);
  for (int i = 0; i < 20; ++i) car.step({car.manual(0.5f, 0.5f, 0)});
  ASSERT_GT(car.out.command.throttle_cmd, 0);
  car.status_age_ns = max_age_ns;  // just at the limit: still fresh
  car.step({car.manual(0.5f, 0.5f, 0)});
  EXPECT_GT(car.out.command.throttle_cmd, 0);
  EXPECT_EQ(car.out.state.driving_allowed, 1);
  const std::int16_t steer = car.out.command.steer_cmd;
  car.status_age_ns = max_age_ns + 1;  // just over
  car.step({car.manual(1.0f, 0.5f, 0)});
  EXPECT_EQ(car.out.command.throttle_cmd, 0);
  EXPECT_GT(car.out.command.brake_cmd, 0);
  EXPECT_EQ(car.out.command.steer_cmd, steer) << "the wheel holds where the gate closed";
  EXPECT_EQ(car.out.state.driving_allowed, 0);
  EXPECT_EQ(car.out.state.watchdog_state, 255) << "no fresh status";
  car.status_age_ns = 0;
  car.watchdog_state = 2;  // Ready: fresh, but not Driving
  car.step({car.manual(0.5f, 0.5f, 0)});
  EXPECT_EQ(car.out.command.throttle_cmd, 0);
  EXPECT_EQ(car.out.state.watchdog_state, 2);
}

TEST(ControlCycle, ADeviceThatFallsSilentOrIsLostIsNamedAndBrakes) {
  ScriptedCar car;
  ASSERT_TRUE(car.settle());
  only_reply(car.step({car.set_mode(CarMode::manual)}), Refusal::accepted);
  car.step({car.manual(0, 0.5f, 0)});
  const auto imu = static_cast<std::size_t>(msg::Device::imu);
  EXPECT_EQ(car.out.state.device_health[imu],
            static_cast<std::uint8_t>(msg::DeviceHealth::streaming));
  // Stale after imu_stale_after_s = 0.1 s. The last sample was read 1 ms before its step: 9
  // steps on it is 91 ms (just under), 10 steps 101 ms (just over).
  car.imu_sends = false;
  for (int i = 0; i < 9; ++i) car.step({car.manual(0, 0.5f, 0)});
  EXPECT_EQ(car.out.state.device_health[imu],
            static_cast<std::uint8_t>(msg::DeviceHealth::streaming));
  car.step({car.manual(0, 0.5f, 0)});
  EXPECT_EQ(car.out.state.device_health[imu], static_cast<std::uint8_t>(msg::DeviceHealth::stale));
  EXPECT_EQ(car.out.command.brake_cmd, 255);
  EXPECT_EQ(car.out.command.throttle_cmd, 0);
  EXPECT_TRUE(car.out.emergency_code & emergency_device_degraded);
  // Latched until the operator stops the run; then a lost link is named too.
  car.imu_sends = true;
  car.step({car.manual(0, 0.5f, 0)});
  EXPECT_EQ(car.out.command.brake_cmd, 255);
  only_reply(car.step({car.set_mode(CarMode::idle)}), Refusal::accepted);
  EXPECT_EQ(car.out.emergency_code, 0U);
  car.links[static_cast<std::size_t>(msg::Device::gps)] = msg::DeviceHealth::lost;
  EXPECT_EQ(only_reply(car.step({car.set_mode(CarMode::manual)}), Refusal::estimate_not_ready),
            "a device is stale or lost");
  EXPECT_EQ(car.out.state.device_health[0], static_cast<std::uint8_t>(msg::DeviceHealth::lost));
}

TEST(ControlCycle, SupervisionStopsACarBeyondTheCrossTrackLimit) {
  const double limit_m = 2.0;  // [car.cycle] max_cross_track_m default
  // The car starts 5 m before the straight route, on its line, and drives 10 deg right of it
  // at 2 m/s: it leaves the route by 0.35 m a second.
  ScriptedCar car;
  car.north_m = -5;
  ASSERT_TRUE(car.settle());
  ASSERT_NO_FATAL_FAILURE(start_autonomous_on(car, ScriptedCar::straight_map()));
  car.heading_deg = 10;
  bool stopped = false;
  double offset_at_stop_m = 0;
  for (int i = 0; i < 2000 && !stopped; ++i) {
    car.speed_mps = std::min(2.0, car.speed_mps + 0.02);  // 2 m/s^2, as the IMU reports it
    const CycleOutputs& out = car.step();
    stopped = (out.emergency_code & emergency_cross_track) != 0;
    if (!stopped) {
      ASSERT_LE(std::fabs(out.state.cross_track_m), limit_m) << "still within: no stop";
      EXPECT_EQ(out.state.control_mode, static_cast<std::uint8_t>(control::ControlMode::following));
    }
    offset_at_stop_m = car.east_m;  // the true offset (the route is the line east = 0)
  }
  ASSERT_TRUE(stopped);
  EXPECT_NEAR(offset_at_stop_m, limit_m, 0.1) << "stopped just over the limit";
  EXPECT_EQ(car.out.command.brake_cmd, 255);
  EXPECT_EQ(car.out.command.throttle_cmd, 0);
  // Latched: the car stays braked though nothing else is wrong, until the operator stops it.
  car.speed_mps = 0;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(car.step().command.brake_cmd, 255);
  only_reply(car.step({car.set_mode(CarMode::stopped)}), Refusal::accepted);
  EXPECT_EQ(car.out.emergency_code & emergency_cross_track, 0U);
}

// As the mission's recorded lap was: waypoints 5.5 m apart round a loop and the last one 0.2 m
// short of the first, so 2.5 m out (the waypoint radius) the car counts both reached while it
// is still on the chord before them. The route offset must come from that chord, not from the
// chords past `next` (2.5 m away: over the 2 m limit, the lap was stopped as off its route).
TEST(ControlCycle, ACarOnALapMapsClosingChordsIsOnItsRoute) {
  const double radius_m = 20, spacing_m = 5.5, pi = 3.14159265358979;
  const double step_rad = spacing_m / radius_m;
  const auto on_circle = [&](double a) {  // clockwise from (0, 0), heading north at a = 0
    return msg::EnuPoint{radius_m * (1 - std::cos(a)), radius_m * std::sin(a)};
  };
  msg::Map lap = ScriptedCar::straight_map();
  lap.waypoint_count = 0;
  lap.closed = true;
  for (double a = 0; a < 2 * pi - step_rad / 2; a += step_rad) {
    lap.waypoints[lap.waypoint_count++] = {on_circle(a), 0.0};
  }
  lap.waypoints[lap.waypoint_count++] = {on_circle(2 * pi - 0.2 / radius_m), 0.0};
  ScriptedCar car;
  ASSERT_TRUE(car.settle());
  ASSERT_NO_FATAL_FAILURE(start_autonomous_on(car, lap, 3));
  // The car drives the circle at 4 m/s for one and a half laps, through the closing chords.
  // The harness moves the car along its heading; the heading turns with the distance driven.
  double a = 0, worst_m = 0;
  for (int i = 0; a < 3 * pi; ++i) {
    car.speed_mps = std::min(4.0, car.speed_mps + 0.02);  // 2 m/s^2, as the IMU reports it
    a += car.speed_mps * 0.01 / radius_m;
    car.heading_deg = a * 180 / pi;
    const CycleOutputs& out = car.step();
    ASSERT_EQ(out.emergency_code & emergency_cross_track, 0U)
        << "stopped as off its route at " << a * 180 / pi << " deg round the lap, offset "
        << out.state.cross_track_m << " m";
    if (i > 200) worst_m = std::max(worst_m, std::fabs(out.state.cross_track_m));
  }
  EXPECT_GE(car.out.state.laps, 1U);
  EXPECT_LT(worst_m, 1.0) << "the chords' sagitta is 0.19 m";
}

// After a run the car holds, disengaged; a sensor falling silent then raises control's
// emergency with no falling edge of engage to clear it (the mission saw codes 6 and 518 that
// `ctl mode idle` never cleared). Idle is the operator's acknowledgement.
TEST(ControlCycle, IdleClearsAnEmergencyRaisedWhileTheCarHeld) {
  ScriptedCar car;
  car.north_m = -5;
  ASSERT_TRUE(car.settle());
  ASSERT_NO_FATAL_FAILURE(start_autonomous_on(car, ScriptedCar::straight_map()));
  for (int i = 0; i < 20; ++i) (void)car.step();
  ASSERT_EQ(car.out.state.control_mode, static_cast<std::uint8_t>(control::ControlMode::following));
  only_reply(car.step({car.set_mode(CarMode::stopped)}), Refusal::accepted);
  for (int i = 0; i < 300 && car.out.state.control_mode !=
                                 static_cast<std::uint8_t>(control::ControlMode::holding);
       ++i) {
    (void)car.step();
  }
  ASSERT_EQ(car.out.state.control_mode, static_cast<std::uint8_t>(control::ControlMode::holding));
  car.imu_sends = false;  // held, disengaged: the IMU falls silent
  for (int i = 0; i < 100; ++i) (void)car.step();
  ASSERT_EQ(car.out.state.control_mode, static_cast<std::uint8_t>(control::ControlMode::emergency));
  ASSERT_NE(car.out.emergency_code, 0U);
  car.imu_sends = true;
  for (int i = 0; i < 100; ++i) (void)car.step();
  EXPECT_NE(car.out.emergency_code, 0U) << "latched while nobody acknowledged it";
  only_reply(car.step({car.set_mode(CarMode::idle)}), Refusal::accepted);
  (void)car.step();
  EXPECT_EQ(car.out.emergency_code, 0U);
  EXPECT_EQ(car.out.state.control_mode, static_cast<std::uint8_t>(control::ControlMode::holding));
  only_reply(car.step({car.set_mode(CarMode::autonomous)}), Refusal::accepted);
  (void)car.step();
  EXPECT_EQ(car.out.state.control_mode, static_cast<std::uint8_t>(control::ControlMode::following))
      << "the car can be driven again";
}

TEST(ControlCycle, TwoCyclesFedTheSameInputsGiveBitIdenticalOutputs) {
  ScriptedCar a, b;
  for (ScriptedCar* car : {&a, &b}) {
    ASSERT_TRUE(car->settle());
    (void)car->step({car->set_mode(CarMode::manual)});
    for (int i = 0; i < 50; ++i) {
      car->east_m += 0.01;
      (void)car->step({car->manual(0.3f, 0.4f, 0)});
    }
  }
  ASSERT_EQ(a.now_ns, b.now_ns);
  EXPECT_EQ(std::memcmp(&a.out.command, &b.out.command, sizeof a.out.command), 0);
  EXPECT_EQ(std::memcmp(&a.out.state, &b.out.state, sizeof a.out.state), 0);
  EXPECT_EQ(a.out.command.imu_read_ns, a.now_ns - 1'000'000) << "the newest sample used";
  EXPECT_GT(a.out.command.gps_read_ns, 0);
}

TEST(ControlCycle, StepNeverCallsTheHeapInAnyMode) {
  if (!rt::alloc_counting_active()) GTEST_SKIP() << "heap counting interposer not linked";
  ScriptedCar car;
  ASSERT_TRUE(car.settle());
  (void)car.step({car.set_mode(CarMode::record)});
  for (int i = 0; i < 400; ++i) {
    car.speed_mps = std::min(5.0, car.speed_mps + 0.05);
    (void)car.step();
  }
  car.speed_mps = 0;
  (void)car.step({car.command(OperatorCommandKind::save_recording)});
  EXPECT_GT(car.cycle.recorded_map().waypoint_count, 1U);
  car.cycle.release_recording();
  (void)car.step({car.command(OperatorCommandKind::load_map)});
  // offer_map_blocking is the non-RT side: outside the counted step().
  ASSERT_EQ(car.cycle.offer_map_blocking(ScriptedCar::straight_map(), 3), "");
  (void)car.step();
  (void)car.step({car.set_mode(CarMode::autonomous)});
  for (int i = 0; i < 100; ++i) (void)car.step();
  msg::OperatorCommand bad = car.manual(2, 0, 0);
  (void)car.step({car.set_mode(CarMode::idle), car.set_mode(CarMode::manual), bad});
  for (int i = 0; i < 50; ++i) (void)car.step({car.manual(0.1f, 0.2f, 0)});
  EXPECT_EQ(car.heap_in_step.total(), 0U)
      << car.heap_in_step.allocations << " allocations, " << car.heap_in_step.frees << " frees";
}

}  // namespace
}  // namespace fsae::car::test
