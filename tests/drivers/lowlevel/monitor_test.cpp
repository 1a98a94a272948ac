// Link monitor timelines, just inside and just outside the ACK timeout, and the ER policy.
// The limits are written again here (0.3 s from original-system.md §2.4), not read from code.
#include <gtest/gtest.h>

#include "drivers/lowlevel/lowlevel_monitor.hpp"
#include "drivers/lowlevel/lowlevel_params.hpp"

namespace fsae::drivers::lowlevel {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr std::int64_t kTimeout = 300 * kMs;

LinkMonitor make() {
  return LinkMonitor(LinkMonitorConfig{kTimeout});
}

TEST(LowLevelMonitor, LinkLostUntilTheFirstAckButNoEmergency) {
  LinkMonitor m = make();
  EXPECT_TRUE(m.step(0).link_lost);
  EXPECT_TRUE(m.step(10'000 * kMs).link_lost);
  EXPECT_FALSE(m.health().emergency_requested);
  EXPECT_EQ(m.health().ack_age_ns, -1);
  m.on_ack(Ack{}, 10'000 * kMs);
  EXPECT_FALSE(m.step(10'000 * kMs).link_lost);
}

TEST(LowLevelMonitor, AckTimeoutBoundary) {
  LinkMonitor m = make();
  m.on_ack(Ack{}, 1000 * kMs);
  EXPECT_FALSE(m.step(1000 * kMs + kTimeout - 1).link_lost);
  EXPECT_FALSE(m.step(1000 * kMs + kTimeout).link_lost);  // "more than" 0.3 s
  EXPECT_FALSE(m.health().emergency_requested);
  const LinkHealth& h = m.step(1000 * kMs + kTimeout + 1);
  EXPECT_TRUE(h.link_lost);
  EXPECT_TRUE(h.emergency_requested);
  EXPECT_EQ(h.cause, EmergencyCause::ack_timeout);
  EXPECT_EQ(h.ack_age_ns, kTimeout + 1);
}

TEST(LowLevelMonitor, FreshAcksKeepTheLinkUpAndLatchSurvivesThem) {
  LinkMonitor m = make();
  for (std::int64_t t = 0; t < 5000 * kMs; t += 50 * kMs) {
    m.on_ack(Ack{}, t);
    ASSERT_FALSE(m.step(t + 49 * kMs).link_lost);
  }
  EXPECT_FALSE(m.health().emergency_requested);
  EXPECT_EQ(m.health().acks, 100U);
  m.step(5000 * kMs + kTimeout);  // last ACK at 4950 ms: 350 ms old
  EXPECT_TRUE(m.health().emergency_requested);
  m.on_ack(Ack{}, 5400 * kMs);
  EXPECT_FALSE(m.step(5400 * kMs).link_lost);
  EXPECT_TRUE(m.health().emergency_requested);  // latched until reset()
  m.reset();
  EXPECT_FALSE(m.step(5400 * kMs).emergency_requested);
}

TEST(LowLevelMonitor, ErrorCodePolicy) {
  // ER0 and ER3 are counted only; ER1, ER2, ER4, ER5, ER6 request an emergency.
  const bool expected[7] = {false, true, true, false, true, true, true};
  for (int code = 0; code < 7; ++code) {
    LinkMonitor m = make();
    m.on_ack(Ack{}, 0);
    m.on_error(ErrorReport{0, static_cast<ErrorCode>(code)}, 10 * kMs);
    const LinkHealth& h = m.step(10 * kMs);
    EXPECT_EQ(h.emergency_requested, expected[code]) << "ER" << code;
    EXPECT_EQ(demands_emergency(static_cast<ErrorCode>(code)), expected[code]);
    EXPECT_EQ(h.errors_by_code[static_cast<std::size_t>(code)], 1U);
    if (expected[code]) {
      EXPECT_EQ(h.cause, EmergencyCause::error_code);
      EXPECT_EQ(static_cast<int>(h.cause_code), code);
    }
  }
}

TEST(LowLevelMonitor, FirstCauseIsKept) {
  LinkMonitor m = make();
  m.on_ack(Ack{}, 0);
  m.on_error(ErrorReport{0, ErrorCode::command_timeout}, 1 * kMs);
  m.on_error(ErrorReport{0, ErrorCode::emergency_brake_active}, 2 * kMs);
  EXPECT_EQ(m.step(3 * kMs).cause_code, ErrorCode::command_timeout);
}

TEST(LowLevelMonitor, BootIsAnEmergencyOnlyOnceTheLinkWasUp) {
  LinkMonitor m = make();
  m.on_boot(0);
  EXPECT_FALSE(m.step(0).emergency_requested);
  m.on_ack(Ack{}, 1 * kMs);
  m.on_boot(2 * kMs);
  EXPECT_TRUE(m.step(2 * kMs).emergency_requested);
  EXPECT_EQ(m.health().cause, EmergencyCause::unexpected_boot);
  EXPECT_EQ(m.health().boots, 2U);
}

TEST(LowLevelMonitor, StatusWithTheEmergencyBrakeLatched) {
  LinkMonitor m = make();
  Status s;
  s.present = field_brake_servo;  // no emergency-brake field: nothing to conclude
  s.emergency_brake = true;
  m.on_status(s, 0);
  EXPECT_FALSE(m.step(0).emergency_requested);
  s.present = field_emergency_brake;
  s.emergency_brake = false;
  m.on_status(s, 0);
  EXPECT_FALSE(m.step(0).emergency_requested);
  s.emergency_brake = true;
  m.on_status(s, 0);
  EXPECT_EQ(m.step(0).cause, EmergencyCause::status_emergency_brake);
}

TEST(LowLevelParams, DefaultsMatchTheOriginalCar) {
  const LowLevelParams p = lowlevel_section().defaults();
  EXPECT_EQ(p.protocol, "arduino-ascii");
  EXPECT_EQ(p.baud, 115200);
  EXPECT_DOUBLE_EQ(p.command_period_s, 0.05);
  EXPECT_DOUBLE_EQ(p.ack_timeout_s, 0.3);
  EXPECT_EQ(to_monitor_config(p).ack_timeout_ns, kTimeout);
  EXPECT_EQ(lowlevel_section().table(), "drivers.lowlevel");
}

}  // namespace
}  // namespace fsae::drivers::lowlevel
