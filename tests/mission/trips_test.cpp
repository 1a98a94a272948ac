// The race mission's safety checks (issue 17 item 6): STOP's stopping distance is judged like a
// kill's, against the braking distance from the speed at the press + 2 m, and a stop for the
// wrong reason is a miss even in the functional (CTest) mode. The limits are written again
// here from the simulated car's declared figures.
#include "tests/mission/trips.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sim/vehicle/vehicle_params.hpp"
#include "tests/mission/report.hpp"

namespace fsae::mission {
namespace {

const Report::Check* find(const std::vector<Report::Check>& checks, const std::string& part) {
  for (const Report::Check& c : checks) {
    if (c.what.find(part) != std::string::npos) return &c;
  }
  return nullptr;
}

Report stopped_from(double speed_mps, double distance_m, const std::string& trip) {
  Report r;
  r.functional = true;
  r.stop.speed_mps = speed_mps;
  r.stop.to_standstill_s = 2.0;
  r.stop.distance_m = distance_m;
  r.stop.limit_m = braking_distance_m(sim::vehicle_section().defaults(), speed_mps) + kKillMarginM;
  r.stop.expected_trip = expected_trip("STOP").reason;
  r.stop.trip = trip;
  return r;
}

TEST(MissionTrips, StopDistanceIsJudgedAgainstTheSpeedAtThePress) {
  // 12 m/s with 325 kg, 3200 N, 0.15 s lag, mu 1.3: 1.8 m + 144 / (2 * 9.846) m + 2 m.
  const double limit_m = 1.8 + 144.0 / (2.0 * 3200.0 / 325.0) + 2.0;
  const Report under = stopped_from(12.0, limit_m - 0.01, "base_stop");
  const Report::Check* c = find(under.checks(), "stopped in");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->met) << c->what;
  EXPECT_TRUE(c->timed);
  const Report over = stopped_from(12.0, limit_m + 0.01, "base_stop");
  c = find(over.checks(), "stopped in");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->met) << c->what;
  // A STOP that never reached standstill has no distance: a miss, not a pass.
  const Report moving = stopped_from(12.0, NAN, "base_stop");
  EXPECT_FALSE(find(moving.checks(), "stopped in")->met);
}

TEST(MissionTrips, AStopForTheWrongReasonIsAMissEvenInTheFunctionalRun) {
  const Report right = stopped_from(8.0, 5.0, "base_stop");
  const Report::Check* c = find(right.checks(), "tripped by");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->met);
  EXPECT_FALSE(c->timed);
  const Report wrong = stopped_from(8.0, 5.0, "base_link_lost");
  c = find(wrong.checks(), "tripped by");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->met) << c->what;
  EXPECT_FALSE(wrong.all_measured_met());

  Report kill;
  kill.functional = true;
  KillFigures k;
  k.process = "fsae-basestation";
  k.speed_mps = 8.0;
  k.stopped = true;
  k.distance_m = 5.0;
  k.limit_m = 9.0;
  k.expected_trip = expected_trip(k.process).reason;
  k.trip = "control_dead";
  kill.kills.push_back(k);
  c = find(kill.checks(), "kill fsae-basestation: tripped by control_dead");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->met);
}

TEST(MissionTrips, EachSafetyStepHasItsReasonAndAnUnknownStepIsRefused) {
  EXPECT_STREQ(expected_trip("STOP").reason, "base_stop");
  EXPECT_STREQ(expected_trip("fsae-control").reason, "control_dead");
  EXPECT_STREQ(expected_trip("fsae-watchdog").reason, kHardwareWatchdog);
  EXPECT_STREQ(expected_trip("fsae-basestation").reason, "base_link_lost");
  EXPECT_STREQ(expected_trip("low-level link").reason, "control_emergency");
  EXPECT_THROW((void)expected_trip("fsae-sim"), std::invalid_argument);
}

}  // namespace
}  // namespace fsae::mission
