// Trips, the latch and the reset: every supervision timeout just under / at / just over, every
// cause, the alarm duration, and reset only on a fresh edge with every cause gone.
#include <gtest/gtest.h>

#include "tests/safety/supervisor_rig.hpp"

namespace fsae::safety::test {
namespace {

Rig driving_rig() {
  Rig r;
  r.arm_to_ready();
  r.ready_to_driving();
  EXPECT_EQ(r.state(), State::driving);
  return r;
}

TEST(SafetyTrip, BaseHeartbeatTimeoutBoundary) {
  Rig r = driving_rig();
  r.auto_heartbeat = false;
  const std::int64_t last = r.in.base.last_heartbeat_ns;
  r.tick(kBaseTimeout - 1);  // 1 ns under: never earlier
  EXPECT_EQ(r.in.now_ns - last, 200 * kMs - 1);
  EXPECT_EQ(r.state(), State::driving);
  EXPECT_TRUE(r.s().base_link_fresh);
  r.tick(1);  // exactly the timeout has passed: this cycle trips, not the next one
  EXPECT_EQ(r.in.now_ns - last, 200 * kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().state_since_ns, last + 200 * kMs);
  EXPECT_EQ(r.s().trip_reason, TripReason::base_link_lost);
  EXPECT_FALSE(r.s().base_link_fresh);
}

TEST(SafetyTrip, NoHeartbeatEverIsLinkLost) {
  Rig r;
  r.auto_heartbeat = false;
  r.in.base.heartbeat_seen = false;
  r.in.base.last_heartbeat_ns = r.in.now_ns;  // a time without a heartbeat means nothing
  r.tick(kMs);
  EXPECT_NE(r.s().causes & cause_bit(TripReason::base_link_lost), 0U);
}

TEST(SafetyTrip, ControlCounterFrozenBoundary) {
  Rig r = driving_rig();
  r.auto_counter = false;
  r.tick(kControlTimeout - 1);
  EXPECT_EQ(r.state(), State::driving);
  r.tick(1);
  EXPECT_EQ(r.state(), State::driving);
  r.tick(1);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::control_frozen);
}

TEST(SafetyTrip, AdvancingCounterKeepsItAliveWhateverItsValue) {
  Rig r = driving_rig();
  r.auto_counter = false;
  for (int i = 0; i < 20; ++i) {
    r.in.control.counter = (i % 2 == 0) ? 5 : 1000;  // restarts count as progress
    r.tick(kControlTimeout);
  }
  EXPECT_EQ(r.state(), State::driving);
  r.in.control.process = ControlProcess::unknown;  // no pid to probe: the counter decides
  r.in.control.counter = 6;
  r.tick(kControlTimeout);
  EXPECT_EQ(r.state(), State::driving);
}

TEST(SafetyTrip, ControlThatComesBackStartsAFreshTimeout) {
  Rig r;
  r.in.control.present = false;
  r.run(10 * kControlTimeout);
  EXPECT_NE(r.s().causes & cause_bit(TripReason::control_dead), 0U);
  r.auto_counter = false;
  r.in.control.present = true;  // same counter value as when it vanished
  r.tick(kMs);
  EXPECT_EQ(r.s().causes, 0U);
  r.tick(kControlTimeout);
  EXPECT_EQ(r.s().causes, 0U);
  r.tick(1);
  EXPECT_EQ(r.s().causes, cause_bit(TripReason::control_frozen));
}

TEST(SafetyTrip, EachCauseTripsWithItsReason) {
  struct Case {
    TripReason reason;
    void (*apply)(Rig&);
  };
  const Case cases[] = {
      {TripReason::base_stop, [](Rig& r) { r.in.base.stop = true; }},
      {TripReason::control_dead, [](Rig& r) { r.in.control.present = false; }},
      {TripReason::control_dead, [](Rig& r) { r.in.control.process = ControlProcess::dead; }},
      {TripReason::control_stopped, [](Rig& r) { r.in.control.process = ControlProcess::stopped; }},
      {TripReason::control_emergency, [](Rig& r) { r.in.control.emergency_code = 42; }},
      {TripReason::dash_estop, [](Rig& r) { r.in.panel.dash_estop = true; }},
      {TripReason::self_check, [](Rig& r) { r.in.self_check_ok = false; }},
  };
  for (bool in_ready : {true, false}) {
    for (const Case& c : cases) {
      Rig r;
      r.arm_to_ready();
      if (!in_ready) r.ready_to_driving();
      c.apply(r);
      r.tick(kMs);
      EXPECT_EQ(r.state(), State::emergency) << to_string(c.reason);
      EXPECT_EQ(r.s().trip_reason, c.reason) << to_string(c.reason);
      EXPECT_EQ(r.s().causes, cause_bit(c.reason)) << to_string(c.reason);
      EXPECT_EQ(r.s().trips, 1U);
      EXPECT_FALSE(r.out.relay_closed);
      EXPECT_TRUE(r.out.brake_applied);
      EXPECT_TRUE(r.out.alarm);
      EXPECT_FALSE(r.out.driving_allowed);
    }
  }
}

TEST(SafetyTrip, StoppedControlTripsAtOnceNotAfterTheTimeout) {
  Rig r = driving_rig();
  r.in.control.process = ControlProcess::stopped;
  r.tick(1);
  EXPECT_EQ(r.s().trip_reason, TripReason::control_stopped);
}

TEST(SafetyTrip, ControlEmergencyCodeIsReported) {
  Rig r = driving_rig();
  r.in.control.emergency_code = 1234;
  r.tick(kMs);
  EXPECT_EQ(r.s().control_emergency_code, 1234U);
  r.in.control.present = false;
  r.tick(kMs);
  EXPECT_EQ(r.s().control_emergency_code, 0U);
}

TEST(SafetyTrip, EmergencyLatchesAndKeepsTheBrakeOn) {
  Rig r = driving_rig();
  r.in.panel.dash_estop = true;
  r.tick(kMs);
  r.in.panel.dash_estop = false;
  r.run(60'000 * kMs, 100 * kMs);  // a minute: the PIC-era software released after 2 s
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().causes, 0U);
  EXPECT_TRUE(r.out.brake_applied);
  EXPECT_FALSE(r.out.relay_closed);
  EXPECT_EQ(r.s().trip_reason, TripReason::dash_estop);
}

TEST(SafetyTrip, AlarmSoundsForItsDurationOnly) {
  Rig r = driving_rig();
  r.in.panel.dash_estop = true;
  r.tick(kMs);
  EXPECT_TRUE(r.out.alarm);
  r.tick(kAlarm - 1);
  EXPECT_TRUE(r.out.alarm);
  r.tick(1);
  EXPECT_FALSE(r.out.alarm);
  EXPECT_EQ(r.state(), State::emergency);
}

TEST(SafetyTrip, FirstReasonStaysWhileLaterCausesAreReported) {
  Rig r = driving_rig();
  r.in.control.emergency_code = 3;
  r.tick(kMs);
  r.in.panel.dash_estop = true;
  r.in.base.stop = true;
  r.tick(kMs);
  EXPECT_EQ(r.s().trip_reason, TripReason::control_emergency);
  EXPECT_EQ(r.s().causes, cause_bit(TripReason::control_emergency) |
                              cause_bit(TripReason::dash_estop) | cause_bit(TripReason::base_stop));
}

TEST(SafetyTrip, SimultaneousCausesReportTheLowestNumbered) {
  Rig r = driving_rig();
  r.in.panel.dash_estop = true;
  r.in.base.stop = true;
  r.tick(kMs);
  EXPECT_EQ(r.s().trip_reason, TripReason::base_stop);
}

TEST(SafetyReset, ResetWhileACausePersistsIsRejected) {
  Rig r = driving_rig();
  r.in.panel.dash_estop = true;
  r.tick(kMs);
  r.in.base.reset = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().rejected_reset, 1U);
  // Clearing the cause with reset still held is not a reset: it needs a new edge.
  r.in.panel.dash_estop = false;
  r.run(100 * kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().rejected_reset, 1U);
  r.in.base.reset = false;
  r.tick(kMs);
  r.in.base.reset = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::off);
  EXPECT_FALSE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
  EXPECT_FALSE(r.out.alarm);
}

TEST(SafetyReset, ResetLeadsToOffWithSupervisionRunningThenANewArming) {
  Rig r = driving_rig();
  r.in.base.stop = true;
  r.tick(kMs);
  r.in.base.stop = false;
  r.in.panel.arm_button = true;  // someone holds arm through the reset
  r.in.base.reset = true;
  r.tick(kMs);
  ASSERT_EQ(r.state(), State::off);
  r.in.base.reset = false;
  r.run(100 * kMs);
  EXPECT_EQ(r.state(), State::off);  // the held button does not arm
  // The PIC's untrip left the heartbeat unwatched; here it is still a cause in Off.
  r.auto_heartbeat = false;
  r.run(kBaseTimeout + kMs, kMs);
  EXPECT_NE(r.s().causes & cause_bit(TripReason::base_link_lost), 0U);
  r.auto_heartbeat = true;
  r.in.panel.arm_button = false;
  r.tick(kMs);
  r.arm_to_ready();
  EXPECT_EQ(r.state(), State::ready);
}

TEST(SafetyReset, ResetOutsideEmergencyDoesNothing) {
  Rig r;
  r.arm_to_ready();
  r.in.base.reset = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().rejected_reset, 0U);
}

TEST(SafetyReset, CausesInOffDoNotLatch) {
  Rig r;
  r.in.panel.dash_estop = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::off);
  EXPECT_EQ(r.s().trips, 0U);
  r.in.panel.dash_estop = false;
  r.tick(kMs);
  EXPECT_EQ(r.s().causes, 0U);
}

}  // namespace
}  // namespace fsae::safety::test
