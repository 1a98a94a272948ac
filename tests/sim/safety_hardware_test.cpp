// sim::SafetyHardware at its boundaries: the external watchdog's timeout (written again here:
// 100 ms, the [sim.safety] default), before the first toggle, a trip and its acknowledgement,
// and the fail-safe brake (applied unless released by a live supervisor and a fresh watchdog).
#include "sim/world/safety_hardware.hpp"

#include <gtest/gtest.h>

namespace fsae::sim {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTimeoutNs = 100 * kMs;

// A supervisor asking to drive: relay closed, brake released.
SupervisorLines driving(bool alive) {
  SupervisorLines l;
  l.trip_relay_closed = true;
  l.brake_requested = false;
  l.alive_level = alive;
  return l;
}

struct Toggled {
  SafetyHardware hw{safety_hardware_section().defaults()};
  bool alive = false;
  // Steps at t with one toggle of the alive line.
  void toggle_at(std::int64_t t) {
    alive = !alive;
    hw.step(t, driving(alive));
  }
  void hold_at(std::int64_t t) { hw.step(t, driving(alive)); }
};

TEST(SafetyHardware, DefaultsAreTheHundredMillisecondWatchdog) {
  EXPECT_DOUBLE_EQ(safety_hardware_section().defaults().watchdog_timeout_s, 0.1);
}

TEST(SafetyHardware, BeforeTheFirstToggleNoPowerAndTheBrakeApplied) {
  SafetyHardware hw(safety_hardware_section().defaults());
  EXPECT_TRUE(hw.brake_applied());  // before any step: nothing released it
  EXPECT_FALSE(hw.drive_power());
  hw.step(0, driving(false));
  hw.step(50 * kMs, driving(false));  // release asked, relay closed, but no toggle yet
  EXPECT_FALSE(hw.drive_power());
  EXPECT_TRUE(hw.brake_applied());
  EXPECT_FALSE(hw.watchdog_fresh());
  EXPECT_FALSE(hw.watchdog_tripped());  // never toggled: not a trip, just default-deny
}

TEST(SafetyHardware, JustUnderTheTimeoutReleasedJustOverBraked) {
  Toggled t;
  t.hold_at(0);
  t.toggle_at(10 * kMs);
  EXPECT_TRUE(t.hw.drive_power());
  EXPECT_FALSE(t.hw.brake_applied());
  t.hold_at(10 * kMs + kTimeoutNs - 1);  // just under
  EXPECT_TRUE(t.hw.drive_power());
  EXPECT_FALSE(t.hw.brake_applied());
  t.hold_at(10 * kMs + kTimeoutNs);  // exactly the timeout: still fresh
  EXPECT_FALSE(t.hw.brake_applied());
  t.hold_at(10 * kMs + kTimeoutNs + 1);  // just over: the release line still reads active
  EXPECT_FALSE(t.hw.drive_power());
  EXPECT_TRUE(t.hw.brake_applied());
  EXPECT_EQ(t.hw.brake_applied_since_ns(), 10 * kMs + kTimeoutNs);  // when the timer ran out
  EXPECT_TRUE(t.hw.watchdog_tripped());
  EXPECT_TRUE(t.hw.alarm());
  EXPECT_EQ(t.hw.watchdog_trips(), 1U);
}

TEST(SafetyHardware, ALateStepDatesTheBrakeFromTheTimeoutNotFromTheStep) {
  Toggled t;
  t.hold_at(0);
  t.toggle_at(10 * kMs);
  t.hold_at(400 * kMs);  // stepped 290 ms late
  EXPECT_TRUE(t.hw.brake_applied());
  EXPECT_EQ(t.hw.brake_applied_since_ns(), 10 * kMs + kTimeoutNs);
}

TEST(SafetyHardware, ATripHoldsTheBrakeUntilAcknowledgedAndToggledAgain) {
  Toggled t;
  t.hold_at(0);
  t.toggle_at(10 * kMs);
  t.hold_at(200 * kMs);  // tripped
  ASSERT_TRUE(t.hw.watchdog_tripped());
  t.toggle_at(205 * kMs);  // toggling again with the relay still closed does not clear it
  t.toggle_at(210 * kMs);
  EXPECT_TRUE(t.hw.watchdog_tripped());
  EXPECT_TRUE(t.hw.brake_applied());
  EXPECT_FALSE(t.hw.drive_power());
  SupervisorLines ack = driving(t.alive);  // the supervisor opens the relay (acknowledges)
  ack.trip_relay_closed = false;
  t.hw.step(215 * kMs, ack);
  EXPECT_TRUE(t.hw.watchdog_tripped());  // acknowledged, not yet toggled
  EXPECT_TRUE(t.hw.brake_applied());
  t.toggle_at(220 * kMs);  // the next toggle clears it
  EXPECT_FALSE(t.hw.watchdog_tripped());
  EXPECT_TRUE(t.hw.drive_power());
  EXPECT_FALSE(t.hw.brake_applied());
  EXPECT_EQ(t.hw.watchdog_trips(), 1U);
}

TEST(SafetyHardware, AFreshWatchdogBrakesWhenTheReleaseLineDrops) {
  Toggled t;
  t.hold_at(0);
  t.toggle_at(10 * kMs);
  ASSERT_FALSE(t.hw.brake_applied());
  SupervisorLines l = driving(!t.alive);
  l.brake_requested = true;  // the release line inactive: released, dead owner or cut wire
  t.hw.step(15 * kMs, l);
  EXPECT_TRUE(t.hw.brake_applied());
  EXPECT_EQ(t.hw.brake_applied_since_ns(), 15 * kMs);
  EXPECT_TRUE(t.hw.drive_power());  // the relay is a separate path
  SupervisorLines absent;           // what a vanished supervisor leaves
  t.hw.step(20 * kMs, absent);
  EXPECT_TRUE(t.hw.brake_applied());
  EXPECT_FALSE(t.hw.drive_power());
}

}  // namespace
}  // namespace fsae::sim
