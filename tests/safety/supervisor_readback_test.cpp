// The read-back of what the safety hardware did (issue 13 item 5): the supervisor trips with
// hardware_mismatch when the relay's or the brake's sense line disagrees with what it
// commanded for the debounce (kReadbackDebounce, 80 ms in the rig, written again there), and
// not a nanosecond earlier; a hardware that follows within the debounce never trips.
#include <gtest/gtest.h>

#include "tests/safety/supervisor_rig.hpp"

namespace fsae::safety::test {
namespace {

Rig wired_rig() {
  Rig r;
  r.ideal_hardware = true;
  r.tick(kMs);
  return r;
}

Rig wired_driving() {
  Rig r = wired_rig();
  r.arm_to_ready();
  r.ready_to_driving();
  r.tick(kMs);  // the hardware follows GO's brake release one step later
  EXPECT_EQ(r.state(), State::driving);
  EXPECT_EQ(r.s().causes, 0U);
  EXPECT_FALSE(r.s().readback_disagrees);
  return r;
}

bool mismatch_cause(const Rig& r) {
  return (r.s().causes & cause_bit(TripReason::hardware_mismatch)) != 0U;
}

TEST(SafetyReadback, FollowingHardwareArmsAndDrives) {
  Rig r = wired_driving();
  EXPECT_EQ(r.s().trips, 0U);
  EXPECT_FALSE(r.out.brake_applied);
  EXPECT_TRUE(r.out.relay_closed);
}

TEST(SafetyReadback, PowerCutJustUnderTheDebounceKeepsDrivingJustOverTrips) {
  Rig r = wired_driving();
  r.ideal_hardware = false;  // the external watchdog cut power; the brake stays as commanded
  r.in.readback.drive_power = false;
  r.tick(kMs);  // first step that sees it
  r.run(kReadbackDebounce - 1, kMs);
  EXPECT_EQ(r.state(), State::driving);
  EXPECT_FALSE(mismatch_cause(r));
  r.tick(1);  // exactly the debounce since the first disagreeing step
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::hardware_mismatch);
  EXPECT_FALSE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
}

TEST(SafetyReadback, BrakeAppliedWhileCommandedReleasedTrips) {
  Rig r = wired_driving();
  r.ideal_hardware = false;
  r.in.readback.brake_applied = true;
  r.run(kReadbackDebounce + kMs, kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::hardware_mismatch);
}

TEST(SafetyReadback, PowerWithTheRelayCommandedOpenTrips) {
  Rig r = wired_rig();
  r.arm_to_ready();
  r.in.panel.dash_estop = true;  // Emergency: relay open ...
  r.tick(kMs);
  r.in.panel.dash_estop = false;
  r.ideal_hardware = false;
  r.in.readback.drive_power = true;  // ... but power still present (welded contact)
  r.in.readback.brake_applied = true;
  r.run(kReadbackDebounce + kMs, kMs);
  EXPECT_TRUE(mismatch_cause(r));
  r.in.base.reset = true;  // a reset is refused while it lasts
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().rejected_reset, 1U);
}

TEST(SafetyReadback, ADisagreementThatEndsRestartsTheDebounce) {
  Rig r = wired_driving();
  r.ideal_hardware = false;
  for (int i = 0; i < 3; ++i) {
    r.in.readback.drive_power = false;
    r.run(kReadbackDebounce - kMs, kMs);  // the first step and 78 more: 79 ms of it
    r.in.readback.drive_power = true;
    r.tick(kMs);
  }
  EXPECT_EQ(r.state(), State::driving);
}

TEST(SafetyReadback, HardwareLaggingTheCommandWithinTheDebounceDoesNotTrip) {
  Rig r = wired_rig();
  r.arm_to_ready();
  r.run(kReadyDelay);
  // GO: the command releases the brake; the hardware follows 79 ms later.
  r.ideal_hardware = false;
  r.in.readback.drive_power = true;
  r.in.readback.brake_applied = true;
  r.in.base.go = true;
  r.tick(kMs);
  ASSERT_EQ(r.state(), State::driving);
  r.run(kReadbackDebounce - kMs, kMs);
  EXPECT_TRUE(r.s().readback_disagrees);
  r.in.readback.brake_applied = false;
  r.run(kReadbackDebounce, kMs);
  EXPECT_EQ(r.state(), State::driving);
  EXPECT_FALSE(r.s().readback_disagrees);
}

TEST(SafetyReadback, InOffADisagreementRefusesArming) {
  Rig r = wired_rig();
  r.ideal_hardware = false;
  r.in.readback.brake_applied = false;  // e.g. a cut brake-sense wire reads "released"
  r.run(kReadbackDebounce + kMs, kMs);
  EXPECT_TRUE(mismatch_cause(r));
  r.in.panel.arm_button = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::off);
  EXPECT_EQ(r.s().last_arm_fault, ArmFault::not_permitted);
  EXPECT_EQ(r.s().trips, 0U);
}

TEST(SafetyReadback, NotWiredIsNeverChecked) {
  Rig r;  // readback.wired = false: a car without sense lines
  r.in.readback.drive_power = true;
  r.in.readback.brake_applied = false;
  r.arm_to_ready();
  r.ready_to_driving();
  r.run(10 * kReadbackDebounce);
  EXPECT_EQ(r.state(), State::driving);
  EXPECT_FALSE(r.s().readback_disagrees);
}

}  // namespace
}  // namespace fsae::safety::test
