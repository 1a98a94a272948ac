// The watchdog reads the safety hardware's sense lines every cycle, trips when they disagree
// with its command for [safety] readback_debounce_s (100 ms by default, written again here),
// and publishes them in WatchdogStatus and the status datagram.
#include <gtest/gtest.h>

#include "tests/safety/watchdog_rig.hpp"

namespace fsae::safety::test {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kDebounceNs = 100 * kMs;

msg::WatchdogStatus status(WatchdogRig& r) {
  msg::WatchdogStatus st{};
  EXPECT_TRUE(r.shm->watchdog.try_load(st));
  return st;
}

TEST(SafetyWatchdogReadback, FollowingHardwareIsPublishedAndDrives) {
  WatchdogRig r(fast_config(), true);
  r.to_driving();
  ASSERT_EQ(r.state(), State::driving);
  r.cycle(5 * kMs);
  const msg::WatchdogStatus st = status(r);
  EXPECT_EQ(st.readback_wired, 1);
  EXPECT_EQ(st.drive_power_sense, 1);
  EXPECT_EQ(st.brake_sense, 0);
  EXPECT_TRUE(r.base.car().last.status.readback_wired);  // the base station sees it too
  EXPECT_TRUE(r.base.car().last.status.drive_power_sense);
  EXPECT_FALSE(r.base.car().last.status.brake_sense);
}

TEST(SafetyWatchdogReadback, PowerCutUnderADrivingCarTripsAfterTheDebounce) {
  WatchdogRig r(fast_config(), true);
  r.to_driving();
  ASSERT_EQ(r.state(), State::driving);
  r.mirror_hardware = false;
  (void)r.hw.drive(Lines::power_sense, false);  // the external watchdog cut drive power
  r.cycle(5 * kMs);                             // the first cycle that reads it
  const std::int64_t first = r.now;
  while (r.now + 5 * kMs - first < kDebounceNs) r.cycle(5 * kMs);
  EXPECT_EQ(r.state(), State::driving);  // 95 ms: just under
  r.cycle(5 * kMs);                      // 100 ms
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.wd->supervisor().state().trip_reason, TripReason::hardware_mismatch);
  const msg::WatchdogStatus st = status(r);
  EXPECT_EQ(st.trip_reason, static_cast<std::uint8_t>(TripReason::hardware_mismatch));
  EXPECT_EQ(st.drive_power_sense, 0);
  EXPECT_FALSE(r.relay());
  EXPECT_TRUE(r.brake());
}

TEST(SafetyWatchdogReadback, WithoutSenseLinesNothingIsChecked) {
  WatchdogRig r(fast_config(), false);
  r.mirror_hardware = false;  // the sense lines stay low: "no power, brake released"
  r.to_driving();
  EXPECT_EQ(r.state(), State::driving);
  EXPECT_EQ(status(r).readback_wired, 0);
}

TEST(SafetyWatchdogReadback, OneSenseLineWithoutTheOtherIsRefused) {
  WatchdogRig r(fast_config(), true);
  WatchdogParams p = r.params;
  p.brake_sense_line = "";
  try {
    Watchdog w(fast_config(), p, r.gpio, r.key, 1, r.car_socket, r.chip, *r.shm);
    FAIL() << "accepted one sense line";
  } catch (const drivers::gpio::GpioError& e) {
    EXPECT_NE(std::string(e.what()).find("both sense lines or neither"), std::string::npos)
        << e.what();
  }
  p = r.params;
  p.brake_sense_line = "alarm";  // an output
  EXPECT_THROW(Watchdog(fast_config(), p, r.gpio, r.key, 1, r.car_socket, r.chip, *r.shm),
               drivers::gpio::GpioError);
}

}  // namespace
}  // namespace fsae::safety::test
