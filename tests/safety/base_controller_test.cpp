// The base station's decisions: STOP at once and exclusive, deliberate sequences for the rest,
// the heartbeat grid, and the status line.
#include "basestation/base_controller.hpp"

#include <gtest/gtest.h>

#include "basestation/status_line.hpp"
#include "safety/heartbeat_wire.hpp"
#include "safety/supervisor.hpp"

namespace fsae::basestation {
namespace {

constexpr std::int64_t kMs = 1'000'000;
constexpr ControllerConfig kConfig{50 * kMs, 3000 * kMs, 500 * kMs};
namespace f = safety::flags;

TEST(SafetyBaseController, HeartbeatsOnAFixedGrid) {
  BaseController c(kConfig);
  EXPECT_EQ(c.poll(0), Send::heartbeat);  // the first at once
  int sent = 0;
  for (std::int64_t t = 2 * kMs; t < 1007 * kMs; t += 7 * kMs) {  // polls off the grid
    if (c.poll(t) == Send::heartbeat) ++sent;
  }
  EXPECT_EQ(sent, 20);  // 20 Hz over one second, despite 7 ms polling
  EXPECT_EQ(c.flags(0), 0);
}

TEST(SafetyBaseController, AStallRestartsTheGridWithoutABurst) {
  BaseController c(kConfig);
  EXPECT_EQ(c.poll(0), Send::heartbeat);
  EXPECT_EQ(c.poll(500 * kMs), Send::heartbeat);
  EXPECT_EQ(c.poll(501 * kMs), Send::nothing);
  EXPECT_EQ(c.poll(549 * kMs), Send::nothing);
  EXPECT_EQ(c.poll(550 * kMs), Send::heartbeat);
}

TEST(SafetyBaseController, StopGoesOutAtOnceAndReplacesHeartbeats) {
  BaseController c(kConfig);
  ASSERT_EQ(c.poll(0), Send::heartbeat);
  c.key('G', kMs);
  c.key('y', 2 * kMs);
  ASSERT_TRUE(c.go());
  c.key(' ', 10 * kMs);
  EXPECT_TRUE(c.stopped());
  EXPECT_FALSE(c.go());
  EXPECT_EQ(c.poll(10 * kMs), Send::stop);  // not waiting for the grid
  for (std::int64_t t = 11 * kMs; t < 2000 * kMs; t += kMs) {
    EXPECT_NE(c.poll(t), Send::heartbeat);
  }
  BaseController d(kConfig);
  d.key('s', 0);
  EXPECT_EQ(d.poll(0), Send::stop);
  BaseController e(kConfig);
  e.stop();
  EXPECT_EQ(e.poll(5), Send::stop);
  EXPECT_EQ(e.poll(6), Send::nothing);
  EXPECT_EQ(e.poll(5 + 50 * kMs), Send::stop);
}

TEST(SafetyBaseController, CommandsNeedTheLetterThenY) {
  BaseController c(kConfig);
  c.key('y', 0);  // y alone does nothing
  c.key('g', 0);  // lower case is not a command
  c.key('y', 0);
  EXPECT_FALSE(c.go());
  c.key('G', 0);
  EXPECT_EQ(c.pending(0), Pending::go);
  c.key('x', kMs);  // anything else cancels
  EXPECT_EQ(c.pending(kMs), Pending::none);
  c.key('y', 2 * kMs);
  EXPECT_FALSE(c.go());
  c.key('A', 0);
  c.key('y', kMs);
  EXPECT_TRUE(c.arm_enable());
  EXPECT_EQ(c.flags(kMs), f::arm_enable);
  c.key('G', 0);
  c.key('y', kMs);
  EXPECT_TRUE(c.go());
  EXPECT_EQ(c.flags(kMs), f::arm_enable | f::go);
  c.key('G', 0);  // on is on: repeating it changes nothing
  c.key('y', kMs);
  EXPECT_TRUE(c.go());
  c.key('N', 0);
  c.key('y', kMs);
  EXPECT_FALSE(c.go());
  c.key('N', 0);
  c.key('y', kMs);
  EXPECT_FALSE(c.go());
  c.key('A', 0);
  c.key('y', kMs);
  EXPECT_TRUE(c.arm_enable());
  c.key('D', 0);
  c.key('y', kMs);
  EXPECT_FALSE(c.arm_enable());
  c.key('A', 0);
  c.key('y', kMs);
  c.key('H', 0);
  c.key('y', kMs);
  EXPECT_TRUE(c.human_on_board());
  EXPECT_EQ(c.flags(kMs), f::arm_enable | f::human_on_board);
}

TEST(SafetyBaseController, ConfirmationTimesOut) {
  BaseController c(kConfig);
  c.key('G', 0);
  EXPECT_EQ(c.pending(3000 * kMs), Pending::go);
  EXPECT_EQ(c.pending(3000 * kMs + 1), Pending::none);
  c.key('y', 3000 * kMs + 1);
  EXPECT_FALSE(c.go());
  c.key('G', 0);
  c.key('y', 3000 * kMs);
  EXPECT_TRUE(c.go());
}

TEST(SafetyBaseController, ResetIsAPulse) {
  BaseController c(kConfig);
  c.key('R', 0);
  c.key('y', 100 * kMs);
  EXPECT_EQ(c.flags(100 * kMs), f::reset);
  EXPECT_EQ(c.flags(600 * kMs - 1), f::reset);
  EXPECT_EQ(c.flags(600 * kMs), 0);
}

TEST(SafetyBaseController, WhileStoppedOnlyClearAndQuitWork) {
  BaseController c(kConfig);
  c.key('A', 0);
  c.key('y', 0);
  c.stop();
  c.key('G', 0);
  c.key('y', 0);
  c.key('R', 0);
  c.key('y', 0);
  EXPECT_FALSE(c.go());
  EXPECT_EQ(c.flags(0) & f::reset, 0);
  c.key('C', 10);
  c.key('y', 20);
  EXPECT_FALSE(c.stopped());
  EXPECT_FALSE(c.arm_enable());  // cleared: permission must be given again
  (void)c.poll(30);
  EXPECT_EQ(c.poll(30 + 50 * kMs), Send::heartbeat);
  c.key('Q', 40);
  EXPECT_FALSE(c.quit_requested());
  c.key('y', 50);
  EXPECT_TRUE(c.quit_requested());
  EXPECT_TRUE(c.stopped());
  EXPECT_STREQ(to_string(Pending::quit), "quit");
  EXPECT_STREQ(to_string(Pending::clear_stop), "clear_stop");
  EXPECT_STREQ(to_string(Pending::none), "none");
  EXPECT_STREQ(to_string(Pending::no_go), "no_go");
  EXPECT_STREQ(to_string(Pending::disarm), "disarm");
}

TEST(SafetyStatusLine, ShowsStateTripLinkAndRtt) {
  BaseController c(kConfig);
  safety::CarStatus car;
  EXPECT_EQ(status_line(car, c, 0, 200 * kMs).rfind("car: no status", 0), 0U);
  car.received = true;
  car.received_ns = 0;
  car.rtt_ns = 1'250'000;
  car.last.status.state = static_cast<std::uint8_t>(safety::State::emergency);
  car.last.status.trip_reason = static_cast<std::uint8_t>(safety::TripReason::base_stop);
  car.last.status.causes = safety::cause_bit(safety::TripReason::base_stop) |
                           safety::cause_bit(safety::TripReason::dash_estop);
  car.last.status.link_quality_permille = 987;
  c.stop();
  const std::string line = status_line(car, c, 100 * kMs, 200 * kMs);
  EXPECT_NE(line.find("emergency"), std::string::npos) << line;
  EXPECT_NE(line.find("trip: base_stop"), std::string::npos) << line;
  EXPECT_NE(line.find("causes: base_stop+dash_estop"), std::string::npos) << line;
  EXPECT_NE(line.find("link: 98.7%"), std::string::npos) << line;
  EXPECT_NE(line.find("rtt: 1.2 ms"), std::string::npos) << line;
  EXPECT_NE(line.find("base: STOP"), std::string::npos) << line;
  EXPECT_NE(line.find("hw: -"), std::string::npos) << line;  // no sense lines
  car.last.status.readback_wired = true;
  car.last.status.brake_sense = true;
  EXPECT_NE(status_line(car, c, 100 * kMs, 200 * kMs).find("hw: power off brake on"),
            std::string::npos);
  car.last.status.drive_power_sense = true;
  car.last.status.brake_sense = false;
  EXPECT_NE(status_line(car, c, 100 * kMs, 200 * kMs).find("hw: power on brake off"),
            std::string::npos);
  EXPECT_NE(status_line(car, c, 201 * kMs, 200 * kMs).find("no status"), std::string::npos);
  BaseController d(kConfig);
  d.key('A', 0);
  EXPECT_NE(status_line(car, d, 0, 200 * kMs).find("confirm arm? (y)"), std::string::npos);
  EXPECT_EQ(cause_names(0), "-");
}

}  // namespace
}  // namespace fsae::basestation
