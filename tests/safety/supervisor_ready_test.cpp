// Ready and Driving: the Formula Student rules (>= ready delay before GO, only a fresh rising
// edge of GO counts, the delay restarts when the throttle pedal is pressed) and the two modes.
#include <gtest/gtest.h>

#include "tests/safety/supervisor_rig.hpp"

namespace fsae::safety::test {
namespace {

TEST(SafetyReady, GoExactlyAtTheReadyDelayIsAccepted) {
  Rig r;
  r.arm_to_ready();
  r.run(kReadyDelay - kMs);
  r.in.base.go = true;
  r.tick(kMs);  // exactly kReadyDelay in Ready
  EXPECT_EQ(r.state(), State::driving);
  EXPECT_TRUE(r.out.relay_closed);
  EXPECT_FALSE(r.out.brake_applied);
  EXPECT_TRUE(r.out.driving_allowed);
  EXPECT_EQ(r.s().rejected_go, 0U);
}

TEST(SafetyReady, GoJustBeforeTheDelayIsRejectedAndMustBeCycled) {
  Rig r;
  r.arm_to_ready();
  r.run(kReadyDelay - kMs);
  r.in.base.go = true;
  r.tick(kMs - 1);  // 1 ns short
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().rejected_go, 1U);
  r.run(kReadyDelay);  // GO still held: no new edge
  EXPECT_EQ(r.state(), State::ready);
  r.in.base.go = false;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::ready);
  r.in.base.go = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::driving);
}

TEST(SafetyReady, GoHeldFromBeforeReadyNeverCounts) {
  Rig r;
  r.in.base.go = true;  // GO on at power-up and held through arming
  r.tick(kMs);
  r.arm_to_ready();
  r.run(2 * kReadyDelay);
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().rejected_go, 0U);
  r.in.base.go = false;
  r.tick(kMs);
  r.in.base.go = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::driving);
}

TEST(SafetyReady, ThrottleRestartsTheReadyDelay) {
  Rig r;
  r.arm_to_ready();
  r.run(kReadyDelay / 2);
  r.in.panel.throttle_pedal = true;
  r.tick(kMs);
  const std::int64_t pressed_at = r.in.now_ns;
  EXPECT_EQ(r.s().ready_clear_since_ns, pressed_at);
  EXPECT_EQ(r.state(), State::ready);  // not a trip, not an abort
  r.in.panel.throttle_pedal = false;
  r.run(kReadyDelay - 2 * kMs);
  r.in.base.go = true;
  r.tick(kMs);  // kReadyDelay - 1 ms after the last press
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().rejected_go, 1U);
  r.in.base.go = false;
  r.tick(kMs);
  r.in.base.go = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::driving);
}

TEST(SafetyReady, GoWhileThrottlePressedIsRejected) {
  Rig r;
  r.arm_to_ready();
  r.run(2 * kReadyDelay);
  r.in.panel.throttle_pedal = true;
  r.in.base.go = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().rejected_go, 1U);
}

TEST(SafetyReady, GoDroppedWhileDrivingTrips) {
  Rig r;
  r.arm_to_ready();
  r.ready_to_driving();
  ASSERT_EQ(r.state(), State::driving);
  r.run(100 * kMs);
  EXPECT_EQ(r.state(), State::driving);
  r.in.base.go = false;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::base_go_dropped);
  EXPECT_FALSE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
  EXPECT_TRUE(r.out.alarm);
}

TEST(SafetyReady, HumanOnBoardReleasesTheBrakeButNeverDrives) {
  Rig r;
  r.in.base.requested_mode = Mode::human_on_board;
  r.arm_to_ready();
  ASSERT_EQ(r.state(), State::ready);
  EXPECT_TRUE(r.out.relay_closed);
  EXPECT_FALSE(r.out.brake_applied);
  EXPECT_FALSE(r.out.driving_allowed);
  r.run(2 * kReadyDelay);
  r.in.base.go = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().rejected_go, 1U);
  // No base station needed with a human on board...
  r.auto_heartbeat = false;
  r.run(10 * kBaseTimeout);
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().causes, 0U);
  // ...but an explicit STOP is always honoured.
  r.in.base.stop = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::base_stop);
  EXPECT_TRUE(r.out.brake_applied);  // the PIC's "no brake with a human on board" hole
}

TEST(SafetyReady, ModeIsLatchedWhenArmingStarts) {
  Rig r;
  r.arm_to_ready();
  ASSERT_EQ(r.s().mode, Mode::driverless);
  // A request for human-on-board mode while armed does not switch supervision off.
  r.in.base.requested_mode = Mode::human_on_board;
  r.run(kReadyDelay);
  EXPECT_EQ(r.s().mode, Mode::driverless);
  EXPECT_TRUE(r.out.brake_applied);
  r.auto_heartbeat = false;
  r.run(kBaseTimeout + kMs, kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::base_link_lost);
}

TEST(SafetyReady, ArmPermissionWithdrawnInReadyOrDrivingTrips) {
  for (bool driving : {false, true}) {
    Rig r;
    r.arm_to_ready();
    if (driving) r.ready_to_driving();
    r.in.base.arm_enable = false;
    r.tick(kMs);
    EXPECT_EQ(r.state(), State::emergency);
    EXPECT_EQ(r.s().trip_reason, TripReason::arm_enable_dropped);
  }
}

TEST(SafetyReady, ModeFollowsTheRequestInOff) {
  Rig r;
  r.in.base.requested_mode = Mode::human_on_board;
  r.tick(kMs);
  EXPECT_EQ(r.s().mode, Mode::human_on_board);
  r.in.base.requested_mode = Mode::driverless;
  r.tick(kMs);
  EXPECT_EQ(r.s().mode, Mode::driverless);
}

}  // namespace
}  // namespace fsae::safety::test
