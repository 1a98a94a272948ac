// Names and the cause set: every enum value has its own name (they are reported everywhere).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "safety/safety_params.hpp"
#include "safety/supervisor.hpp"

namespace fsae::safety {
namespace {

TEST(SafetyNames, EveryTripReasonHasADistinctName) {
  std::set<std::string> names;
  for (int i = 0; i < kTripReasonCount; ++i) {
    names.insert(to_string(static_cast<TripReason>(i)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kTripReasonCount));
  EXPECT_EQ(names.count("unknown"), 0U);
  EXPECT_STREQ(to_string(TripReason::base_link_lost), "base_link_lost");
  EXPECT_STREQ(to_string(static_cast<TripReason>(kTripReasonCount)), "unknown");
}

TEST(SafetyNames, OtherEnums) {
  EXPECT_STREQ(to_string(ArmFault::none), "none");
  EXPECT_STREQ(to_string(ArmFault::released_early), "released_early");
  EXPECT_STREQ(to_string(ArmFault::throttle_pressed), "throttle_pressed");
  EXPECT_STREQ(to_string(ArmFault::cause_active), "cause_active");
  EXPECT_STREQ(to_string(ArmFault::not_permitted), "not_permitted");
  EXPECT_STREQ(to_string(static_cast<ArmFault>(99)), "unknown");
  const char* states[] = {"off", "arming", "ready", "driving", "emergency"};
  for (int i = 0; i < 5; ++i) EXPECT_STREQ(to_string(static_cast<State>(i)), states[i]);
  EXPECT_STREQ(to_string(static_cast<State>(5)), "unknown");
  EXPECT_STREQ(to_string(Mode::driverless), "driverless");
  EXPECT_STREQ(to_string(Mode::human_on_board), "human_on_board");
  const char* steps[] = {"idle",    "debounce", "hold",         "relay_settle",
                         "confirm", "settle",   "wait_release", "release_settle"};
  for (int i = 0; i < 8; ++i) EXPECT_STREQ(to_string(static_cast<ArmStep>(i)), steps[i]);
  EXPECT_STREQ(to_string(static_cast<ArmStep>(8)), "unknown");
}

TEST(SafetyNames, CauseSetBitsAndFirstCause) {
  EXPECT_EQ(cause_bit(TripReason::none), 0U);
  EXPECT_EQ(cause_bit(TripReason::base_stop), 2U);
  EXPECT_EQ(cause_bit(TripReason::arm_enable_dropped), 1U << 10);
  EXPECT_EQ(cause_bit(TripReason::hardware_mismatch), 1U << 11);
  EXPECT_EQ(first_cause(0), TripReason::none);
  // Bits that name no reason are ignored.
  EXPECT_EQ(first_cause(1U), TripReason::none);
  EXPECT_EQ(first_cause(1U << kTripReasonCount), TripReason::none);
  for (int i = 1; i < kTripReasonCount; ++i) {
    const auto r = static_cast<TripReason>(i);
    EXPECT_EQ(first_cause(cause_bit(r)), r);
    EXPECT_EQ(first_cause(cause_bit(r) | cause_bit(TripReason::hardware_mismatch)), r);
  }
}

TEST(SafetyNames, CauseSetsReadAsNamesInReasonOrder) {
  EXPECT_EQ(cause_names(0), "none");
  // Bits that name no reason (bit 0 is none's, bits past the last reason) are left out.
  EXPECT_EQ(cause_names(1U | (1U << kTripReasonCount)), "none");
  EXPECT_EQ(cause_names(cause_bit(TripReason::base_stop)), "base_stop");
  EXPECT_EQ(cause_names(cause_bit(TripReason::hardware_mismatch)), "hardware_mismatch");
  EXPECT_EQ(
      cause_names(cause_bit(TripReason::control_dead) | cause_bit(TripReason::base_link_lost)),
      "base_link_lost|control_dead");
  EXPECT_EQ(
      cause_names(cause_bit(TripReason::hardware_mismatch) | cause_bit(TripReason::base_stop), '+'),
      "base_stop+hardware_mismatch");
  std::string all;
  CauseSet every = 0;
  for (int i = 1; i < kTripReasonCount; ++i) {
    const auto r = static_cast<TripReason>(i);
    every |= cause_bit(r);
    all += std::string(all.empty() ? "" : "|") + to_string(r);
  }
  EXPECT_EQ(cause_names(every), all);
}

TEST(SafetyParams, DefaultsAreThePicAndRuleFigures) {
  const SafetyParams p = safety_section().defaults();
  const SupervisorConfig c = to_supervisor_config(p);
  EXPECT_EQ(c.arm_debounce_ns, 20'000'000);
  EXPECT_EQ(c.arm_hold_ns, 4'000'000'000);
  EXPECT_EQ(c.relay_settle_ns, 200'000'000);
  EXPECT_EQ(c.arm_confirm_ns, 4'000'000'000);
  EXPECT_EQ(c.arm_settle_ns, 10'000'000'000);
  EXPECT_EQ(c.release_settle_ns, 2'000'000'000);
  EXPECT_EQ(c.ready_delay_ns, 5'000'000'000);
  EXPECT_EQ(c.base_timeout_ns, 200'000'000);
  EXPECT_EQ(c.control_timeout_ns, 30'000'000);
  EXPECT_EQ(c.emergency_alarm_ns, 15'000'000'000);
  EXPECT_EQ(c.readback_debounce_ns, 100'000'000);
}

TEST(SafetyParams, ConversionRoundsToTheNearestNanosecond) {
  SafetyParams p = safety_section().defaults();
  p.base_timeout_s = 0.2000000004;
  p.control_timeout_s = 0.0300000006;
  const SupervisorConfig c = to_supervisor_config(p);
  EXPECT_EQ(c.base_timeout_ns, 200'000'000);
  EXPECT_EQ(c.control_timeout_ns, 30'000'001);
}

TEST(SafetyParams, ReadyDelayCannotGoBelowTheRule) {
  const auto& params = safety_section().params();
  bool found = false;
  for (const auto& param : params) {
    if (param.spec().key == "ready_delay_s") {
      found = true;
      EXPECT_EQ(param.spec().real_min, 5.0);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(safety_section().table(), "safety");
}

}  // namespace
}  // namespace fsae::safety
