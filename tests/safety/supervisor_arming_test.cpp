// The arming sequence of the original PIC (research/original-system.md §2.5) with its
// throttle-pedal interlock, every step boundary just under and exactly at its duration.
#include <gtest/gtest.h>

#include "tests/safety/supervisor_rig.hpp"

namespace fsae::safety::test {
namespace {

// Enters Arming at the current time and returns that time.
std::int64_t press_arm(Rig& r) {
  r.in.panel.arm_button = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::arming);
  return r.in.now_ns;
}

TEST(SafetyArming, PowerUpIsOffRelayOpenBrakeApplied) {
  Rig r;
  EXPECT_EQ(r.state(), State::off);
  EXPECT_FALSE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
  EXPECT_FALSE(r.out.alarm);
  EXPECT_FALSE(r.out.driving_allowed);
  EXPECT_EQ(r.s().arm_step, ArmStep::idle);
}

TEST(SafetyArming, ButtonHeldAtPowerUpMustBeReleasedFirst) {
  Rig r;  // first step had the button released; make a fresh rig with it held
  Supervisor sup{rig_config()};
  SupervisorInputs in = r.in;
  in.panel.arm_button = true;
  for (int i = 0; i < 10; ++i) {
    in.now_ns += 10 * kMs;
    ++in.control.counter;
    in.base.last_heartbeat_ns = in.now_ns;
    sup.step(in);
    EXPECT_EQ(sup.state().state, State::off);
  }
  in.panel.arm_button = false;
  in.now_ns += kMs;
  ++in.control.counter;
  in.base.last_heartbeat_ns = in.now_ns;
  sup.step(in);
  in.panel.arm_button = true;
  in.now_ns += kMs;
  ++in.control.counter;
  in.base.last_heartbeat_ns = in.now_ns;
  sup.step(in);
  EXPECT_EQ(sup.state().state, State::arming);
}

TEST(SafetyArming, EveryStepEndsExactlyAtItsDuration) {
  Rig r;
  const std::int64_t t0 = press_arm(r);
  EXPECT_EQ(r.s().arm_step, ArmStep::debounce);
  EXPECT_EQ(r.s().state_since_ns, t0);
  struct Step {
    ArmStep step;
    std::int64_t duration;
    ArmStep next;
  };
  const Step steps[] = {{ArmStep::debounce, kDebounce, ArmStep::hold},
                        {ArmStep::hold, kHold, ArmStep::relay_settle},
                        {ArmStep::relay_settle, kRelaySettle, ArmStep::confirm},
                        {ArmStep::confirm, kConfirm, ArmStep::settle},
                        {ArmStep::settle, kSettle, ArmStep::wait_release}};
  for (const Step& st : steps) {
    ASSERT_EQ(r.s().arm_step, st.step) << to_string(st.step);
    r.tick(st.duration - 1);
    EXPECT_EQ(r.s().arm_step, st.step) << "just under " << to_string(st.step);
    r.tick(1);
    EXPECT_EQ(r.s().arm_step, st.next) << "exactly at " << to_string(st.step);
    EXPECT_EQ(r.s().step_since_ns, r.in.now_ns);
  }
  // Holding on does not finish arming: the button must be let go.
  r.run(10 * kSettle);
  EXPECT_EQ(r.s().arm_step, ArmStep::wait_release);
  r.in.panel.arm_button = false;
  r.tick(kMs);
  EXPECT_EQ(r.s().arm_step, ArmStep::release_settle);
  r.tick(kReleaseSettle - 1);
  EXPECT_EQ(r.state(), State::arming);
  r.tick(1);
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_EQ(r.s().arm_step, ArmStep::idle);
  EXPECT_EQ(r.s().ready_clear_since_ns, r.in.now_ns);
  EXPECT_EQ(r.s().arm_aborts, 0U);
}

TEST(SafetyArming, RelayClosesFromTheRelaySettleStepOnwardOnly) {
  Rig r;
  press_arm(r);
  r.tick(kDebounce);
  EXPECT_EQ(r.s().arm_step, ArmStep::hold);
  r.tick(kHold - 1);
  EXPECT_FALSE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
  r.tick(1);
  EXPECT_EQ(r.s().arm_step, ArmStep::relay_settle);
  EXPECT_TRUE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
  EXPECT_FALSE(r.out.driving_allowed);
  r.tick(kRelaySettle);
  EXPECT_TRUE(r.out.relay_closed);
  r.tick(kConfirm);
  r.tick(kSettle);
  EXPECT_TRUE(r.out.relay_closed);
  r.in.panel.arm_button = false;
  r.tick(kMs);
  EXPECT_TRUE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
}

TEST(SafetyArming, ReleasingEarlyInAnyHoldStepAborts) {
  for (int abort_in = 0; abort_in < 4; ++abort_in) {
    Rig r;
    press_arm(r);
    const std::int64_t durations[] = {kDebounce, kHold, kRelaySettle, kConfirm};
    for (int i = 0; i < abort_in; ++i) r.tick(durations[i]);
    r.tick(durations[abort_in] / 2);
    ASSERT_EQ(r.state(), State::arming);
    r.in.panel.arm_button = false;
    r.tick(kMs);
    EXPECT_EQ(r.state(), State::off) << "step " << abort_in;
    EXPECT_EQ(r.s().last_arm_fault, ArmFault::released_early);
    EXPECT_EQ(r.s().arm_aborts, 1U);
    EXPECT_FALSE(r.out.relay_closed);
  }
}

TEST(SafetyArming, LettingGoDuringSettleIsAllowed) {
  Rig r;
  press_arm(r);
  r.tick(kDebounce);
  r.tick(kHold);
  r.tick(kRelaySettle);
  r.tick(kConfirm);
  ASSERT_EQ(r.s().arm_step, ArmStep::settle);
  r.in.panel.arm_button = false;
  r.tick(kSettle - 1);
  EXPECT_EQ(r.s().arm_step, ArmStep::settle);
  r.tick(1);
  EXPECT_EQ(r.s().arm_step, ArmStep::wait_release);
  r.tick(kMs);
  EXPECT_EQ(r.s().arm_step, ArmStep::release_settle);
}

TEST(SafetyArming, ThrottleInAnyStepAborts) {
  const ArmStep expected[] = {ArmStep::debounce,      ArmStep::hold,   ArmStep::relay_settle,
                              ArmStep::confirm,       ArmStep::settle, ArmStep::wait_release,
                              ArmStep::release_settle};
  for (int abort_in = 0; abort_in < 7; ++abort_in) {
    Rig r;
    press_arm(r);
    const std::int64_t durations[] = {kDebounce, kHold, kRelaySettle, kConfirm, kSettle};
    for (int i = 0; i < abort_in && i < 5; ++i) r.tick(durations[i]);
    if (abort_in == 6) {
      r.in.panel.arm_button = false;
      r.tick(kMs);
      r.tick(kReleaseSettle / 2);
    }
    ASSERT_EQ(r.state(), State::arming) << abort_in;
    ASSERT_EQ(r.s().arm_step, expected[abort_in]);
    r.in.panel.throttle_pedal = true;
    r.tick(kMs);
    EXPECT_EQ(r.state(), State::off) << "step " << abort_in;
    EXPECT_EQ(r.s().last_arm_fault, ArmFault::throttle_pressed);
    EXPECT_FALSE(r.out.relay_closed);
  }
}

TEST(SafetyArming, ThrottleHeldWhenArmIsPressedRefusesArming) {
  Rig r;
  r.in.panel.throttle_pedal = true;
  r.in.panel.arm_button = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::off);
  EXPECT_EQ(r.s().last_arm_fault, ArmFault::throttle_pressed);
  EXPECT_EQ(r.s().arm_aborts, 1U);
  // Releasing the pedal while still holding arm does not start: a fresh press is needed.
  r.in.panel.throttle_pedal = false;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::off);
  EXPECT_EQ(r.s().arm_aborts, 1U);
  r.in.panel.arm_button = false;
  r.tick(kMs);
  press_arm(r);
}

TEST(SafetyArming, AbortNeedsAFreshPress) {
  Rig r;
  press_arm(r);
  r.in.panel.throttle_pedal = true;
  r.tick(kMs);
  ASSERT_EQ(r.state(), State::off);
  r.in.panel.throttle_pedal = false;
  r.run(100 * kMs);  // arm still held
  EXPECT_EQ(r.state(), State::off);
  r.in.panel.arm_button = false;
  r.tick(kMs);
  press_arm(r);
}

TEST(SafetyArming, DriverlessNeedsArmPermissionFromTheBase) {
  Rig r;
  r.in.base.arm_enable = false;
  r.in.panel.arm_button = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::off);
  EXPECT_EQ(r.s().last_arm_fault, ArmFault::not_permitted);
  r.in.panel.arm_button = false;
  r.in.base.arm_enable = true;
  r.tick(kMs);
  press_arm(r);
}

TEST(SafetyArming, HumanOnBoardArmsWithoutBasePermissionOrLink) {
  Rig r;
  r.auto_heartbeat = false;
  r.in.base.arm_enable = false;
  r.in.base.requested_mode = Mode::human_on_board;
  r.run(2 * kBaseTimeout);
  press_arm(r);
  EXPECT_EQ(r.s().mode, Mode::human_on_board);
}

TEST(SafetyArming, AnyCauseRefusesArming) {
  struct Case {
    const char* name;
    void (*apply)(Rig&);
  };
  const Case cases[] = {
      {"estop", [](Rig& r) { r.in.panel.dash_estop = true; }},
      {"self check", [](Rig& r) { r.in.self_check_ok = false; }},
      {"base stop", [](Rig& r) { r.in.base.stop = true; }},
      {"control absent", [](Rig& r) { r.in.control.present = false; }},
      {"control dead", [](Rig& r) { r.in.control.process = ControlProcess::dead; }},
      {"control stopped", [](Rig& r) { r.in.control.process = ControlProcess::stopped; }},
      {"control emergency", [](Rig& r) { r.in.control.emergency_code = 7; }},
      {"base lost",
       [](Rig& r) {
         r.auto_heartbeat = false;
         r.run(kBaseTimeout + kMs);
       }},
      {"control frozen",
       [](Rig& r) {
         r.auto_counter = false;
         r.run(kControlTimeout + kMs);
       }},
  };
  for (const Case& c : cases) {
    Rig r;
    c.apply(r);
    r.in.panel.arm_button = true;
    r.tick(kMs);
    EXPECT_EQ(r.state(), State::off) << c.name;
    EXPECT_EQ(r.s().last_arm_fault, ArmFault::not_permitted) << c.name;
    EXPECT_NE(r.s().causes, 0U) << c.name;
  }
}

TEST(SafetyArming, CauseDuringArmingTrips) {
  Rig r;
  press_arm(r);
  r.tick(kDebounce);
  r.tick(kHold / 2);
  r.in.panel.dash_estop = true;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::dash_estop);
  EXPECT_EQ(r.s().arm_step, ArmStep::idle);
}

TEST(SafetyArming, ArmPermissionWithdrawnDuringArmingTrips) {
  Rig r;
  press_arm(r);
  r.in.base.arm_enable = false;
  r.tick(kMs);
  EXPECT_EQ(r.state(), State::emergency);
  EXPECT_EQ(r.s().trip_reason, TripReason::arm_enable_dropped);
}

TEST(SafetyArming, ReachesReadyWithTheRigSequence) {
  Rig r;
  r.arm_to_ready();
  EXPECT_EQ(r.state(), State::ready);
  EXPECT_TRUE(r.out.relay_closed);
  EXPECT_TRUE(r.out.brake_applied);
  EXPECT_FALSE(r.out.driving_allowed);
}

}  // namespace
}  // namespace fsae::safety::test
