// What issue 15 asks of each unit, read from the files themselves: Type=notify, who has
// WatchdogSec=, RT limits and capabilities for the non-root user and no unit-wide FIFO policy
// (which would make every thread FIFO), the watchdog started first and needed by control.
#include <gtest/gtest.h>

#include <string>

#include "tests/deploy/unit_file.hpp"

namespace fsae::deploy::test {
namespace {

std::string unit(const std::string& name) {
  return std::string(FSAE_DEPLOY_DIR) + "/systemd/" + name + ".service";
}

TEST(UnitFiles, EveryUnitIsNotifyRestartsOnFailureAndRunsAsFsae) {
  for (const char* name : {"fsae-watchdog", "fsae-control", "fsae-operator", "fsae-basestation"}) {
    const auto s = service_keys(unit(name));
    EXPECT_EQ(s.at("Type"), "notify") << name;
    EXPECT_EQ(s.at("NotifyAccess"), "main") << name;
    EXPECT_EQ(s.at("Restart"), "on-failure") << name;
    EXPECT_EQ(s.at("User"), "fsae") << name;
    EXPECT_EQ(s.count("CPUSchedulingPolicy"), 0U) << name << ": no unit-wide scheduling policy";
    EXPECT_EQ(s.count("CPUSchedulingPriority"), 0U) << name;
    EXPECT_EQ(s.at("ExecStart").rfind(std::string("/usr/bin/") + name + " ", 0), 0U) << name;
  }
}

TEST(UnitFiles, TheLivenessChainHasWatchdogSecAndTheRtUnitsTheirLimits) {
  for (const char* name : {"fsae-watchdog", "fsae-control", "fsae-basestation"}) {
    const auto s = service_keys(unit(name));
    ASSERT_EQ(s.count("WatchdogSec"), 1U) << name;
    // At least two of our pings per timeout, and short enough to matter (the ping interval is
    // half the timeout; the control sample a quarter).
    const long long usec = span_usec(s.at("WatchdogSec"));
    EXPECT_GE(usec, 1'000'000) << name;
    EXPECT_LE(usec, 5'000'000) << name;
  }
  EXPECT_EQ(service_keys(unit("fsae-operator")).count("WatchdogSec"), 0U)
      << "the operator is not in the liveness chain";
  for (const char* name : {"fsae-watchdog", "fsae-control"}) {
    const auto s = service_keys(unit(name));
    EXPECT_EQ(s.at("LimitMEMLOCK"), "infinity") << name;
    // Above the watchdog's FIFO 90 and control's 80 (their [watchdog]/[loop] defaults).
    EXPECT_GE(std::stoi(s.at("LimitRTPRIO")), 91) << name;
    EXPECT_EQ(s.at("AmbientCapabilities"), "CAP_SYS_NICE CAP_IPC_LOCK") << name;
  }
}

TEST(UnitFiles, ControlNeedsTheWatchdogAndStartsAfterIt) {
  const auto c = section_keys(unit("fsae-control"), "[Unit]");
  EXPECT_NE(c.at("Requires").find("fsae-watchdog.service"), std::string::npos);
  EXPECT_NE(c.at("After").find("fsae-watchdog.service"), std::string::npos);
  const auto w = section_keys(unit("fsae-watchdog"), "[Unit]");
  EXPECT_NE(w.at("Before").find("fsae-control.service"), std::string::npos);
  EXPECT_EQ(w.count("Requires"), 0U) << "the watchdog needs no other service of ours";
}

}  // namespace
}  // namespace fsae::deploy::test
