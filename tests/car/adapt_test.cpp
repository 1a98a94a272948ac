// The adapters between the parts, each alone: control's normalised command to the Arduino's
// raw units, the watchdog's status and its age to the gate (boundaries just under and over the
// age limit, the limit written again here), the estimate into the map frame, and the lidar's
// objects placed by the fused pose.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "car/adapt/actuator.hpp"
#include "car/adapt/control_input.hpp"
#include "car/adapt/safety_gate.hpp"
#include "car/adapt/sightings.hpp"
#include "car/cycle/control_cycle.hpp"
#include "msg/control_segment.hpp"
#include "safety/supervisor.hpp"

namespace fsae::car::adapt {
namespace {

static_assert(kMaxRepliesPerCycle == msg::kOperatorRingSlots,
              "one reply slot per command the loop can drain from the ring");

msg::ActuatorCommand raw(double steering, double throttle, double brake) {
  msg::ActuatorCommand out{};
  to_raw_command({steering, throttle, brake}, out);
  return out;
}

TEST(ActuatorAdapter, FullScaleIsTheFirmwaresRangeAndBeyondIsClamped) {
  EXPECT_EQ(raw(1.0, 0, 0).steer_cmd, 127);
  EXPECT_EQ(raw(-1.0, 0, 0).steer_cmd, -127);
  EXPECT_EQ(raw(0.5, 0, 0).steer_cmd, 64);  // 63.5 rounds away from zero
  EXPECT_EQ(raw(3.0, 0, 0).steer_cmd, 127);
  EXPECT_EQ(raw(-3.0, 0, 0).steer_cmd, -128);
  EXPECT_EQ(raw(0, 1.0, 0).throttle_cmd, 255);
  EXPECT_EQ(raw(0, 2.0, 0).throttle_cmd, 255);
  EXPECT_EQ(raw(0, -1.0, 0).throttle_cmd, 0);
  EXPECT_EQ(raw(0, 0, 1.0).brake_cmd, 255);
  EXPECT_EQ(raw(0, 0, 0.627).brake_cmd, 160);
  EXPECT_EQ(raw(0, 0, 0).version, msg::ActuatorCommand::kVersion);
}

TEST(ActuatorAdapter, NeverThrottleAndBrakeTogether) {
  const msg::ActuatorCommand both = raw(0, 0.8, 0.1);
  EXPECT_EQ(both.throttle_cmd, 0);
  EXPECT_EQ(both.brake_cmd, 26);
  // A brake that rounds to 0 raw units does not cancel the throttle.
  EXPECT_EQ(raw(0, 0.8, 0.001).throttle_cmd, 204);
}

TEST(ActuatorAdapter, NotANumberCommandsNothing) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const msg::ActuatorCommand c = raw(nan, nan, nan);
  EXPECT_EQ(c.steer_cmd, 0);
  EXPECT_EQ(c.throttle_cmd, 0);
  EXPECT_EQ(c.brake_cmd, 0);
  const drivers::lowlevel::ActuatorCommand l = to_lowlevel(raw(-1, 0, 1));
  EXPECT_EQ(l.steer_cmd, -127);
  EXPECT_EQ(l.brake_cmd, 255);
}

msg::WatchdogStatus driving_at(std::int64_t stamp_ns) {
  msg::WatchdogStatus s{};
  s.version = msg::WatchdogStatus::kVersion;
  s.stamp_ns = stamp_ns;
  s.state = static_cast<std::uint8_t>(safety::State::driving);
  s.driving_allowed = 1;
  return s;
}

TEST(SafetyGateAdapter, AFreshDrivingStatusAllowsAndAnOldOneDoesNot) {
  const std::int64_t limit_ns = 100'000'000;  // [car.cycle] watchdog_status_max_age_s default
  const std::int64_t now = 5'000'000'000;
  EXPECT_TRUE(to_safety_gate(true, driving_at(now), now, limit_ns).driving_allowed);
  EXPECT_TRUE(to_safety_gate(true, driving_at(now - limit_ns + 1), now, limit_ns).driving_allowed);
  EXPECT_TRUE(to_safety_gate(true, driving_at(now - limit_ns), now, limit_ns).driving_allowed);
  EXPECT_FALSE(to_safety_gate(true, driving_at(now - limit_ns - 1), now, limit_ns).driving_allowed);
  EXPECT_FALSE(to_safety_gate(true, driving_at(now + 1), now, limit_ns).driving_allowed)
      << "a status from the future is not trusted";
  EXPECT_FALSE(to_safety_gate(false, driving_at(now), now, limit_ns).driving_allowed);
}

TEST(SafetyGateAdapter, AnyStateButDrivingOrAnotherLayoutIsNotAllowed) {
  const std::int64_t now = 1'000'000'000, limit_ns = 100'000'000;
  for (const safety::State st : {safety::State::off, safety::State::arming, safety::State::ready,
                                 safety::State::emergency}) {
    msg::WatchdogStatus s = driving_at(now);
    s.state = static_cast<std::uint8_t>(st);
    EXPECT_FALSE(to_safety_gate(true, s, now, limit_ns).driving_allowed) << int(st);
  }
  msg::WatchdogStatus not_permitted = driving_at(now);
  not_permitted.driving_allowed = 0;
  EXPECT_FALSE(to_safety_gate(true, not_permitted, now, limit_ns).driving_allowed);
  msg::WatchdogStatus other = driving_at(now);
  other.version = msg::WatchdogStatus::kVersion + 1;
  EXPECT_FALSE(to_safety_gate(true, other, now, limit_ns).driving_allowed);
}

TEST(ControlInputAdapter, TheEstimateGoesIntoTheMapFrameWithTheLandmarkOffset) {
  // The map's datum 100 m east of the run's: a point at the run's 100 m east is the map's 0.
  const estimation::GeoFrame run({-31.98, 115.81, 20});
  const estimation::Geodetic map_origin = run.to_geodetic({100, 0, 0});
  const MapFrames frames{
      run, control::map::LocalFrame({map_origin.lat_deg, map_origin.lon_deg, map_origin.alt_m})};
  estimation::NavEstimate e;
  e.east_m = 100;
  e.north_m = 10;
  e.heading_rad = 1.0;
  e.speed_mps = 4;
  e.yaw_rate_radps = 0.2;
  e.not_initialised = e.imu_stale = e.gps_stale = false;
  const control::Estimate c = to_control_estimate(e, frames, {0.5, -0.25}, 42);
  EXPECT_NEAR(c.position.east_m, 0.5, 1e-3);
  EXPECT_NEAR(c.position.north_m, 9.75, 1e-3);
  EXPECT_EQ(c.stamp_ns, 42);
  EXPECT_DOUBLE_EQ(c.heading_rad, 1.0);
  EXPECT_DOUBLE_EQ(c.yaw_rate_radps, 0.2);
  EXPECT_FALSE(c.stale);
  e.gps_stale = true;
  EXPECT_TRUE(to_control_estimate(e, 0).stale);
  const control::supervision::SensorHealth h = to_sensor_health(e, false);
  EXPECT_TRUE(h.gps_stale);
  EXPECT_FALSE(h.imu_stale);
  EXPECT_FALSE(h.lowlevel_stale);
}

TEST(SightingsAdapter, AnObjectAheadIsPlacedAheadOfTheLidarAndFarOnesAreDropped) {
  drivers::ibeo::IbeoObjectList list;
  list.object_count = 2;
  list.objects[0].reference_x_m = 5;  // 5 m ahead of the lidar, 1 m left
  list.objects[0].reference_y_m = 1;
  list.objects[1].reference_x_m = 20;  // beyond 15 m
  std::array<control::map::EnuPoint, 4> out{};
  // Heading east (compass 90 deg): forward is +east, left is +north.
  const SightingPose pose{{10, 20}, M_PI / 2};
  const std::size_t n = place_objects(list, pose, 1.4, 0.0, 15.0, out);
  ASSERT_EQ(n, 1U);
  EXPECT_NEAR(out[0].east_m, 10 + 6.4, 1e-9);
  EXPECT_NEAR(out[0].north_m, 21, 1e-9);
}

}  // namespace
}  // namespace fsae::car::adapt
