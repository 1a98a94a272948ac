// The sd_notify(3) messages as the service manager reads them, and the liveness rule's
// boundaries (limits written again here, independently of the code).
#include "deploy/notify/notify_message.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "deploy/notify/loop_liveness.hpp"

namespace fsae::deploy {
namespace {

TEST(NotifyMessage, ReadyWithStatusIsTwoAssignments) {
  EXPECT_EQ(format_notify(ready_message("devices up")), "READY=1\nSTATUS=devices up\n");
  EXPECT_EQ(format_notify(watchdog_message()), "WATCHDOG=1\n");
  EXPECT_EQ(format_notify(stopping_message()), "STOPPING=1\n");
}

TEST(NotifyMessage, EmptyOrMultiLineIsRefusedNamingWhy) {
  try {
    (void)format_notify(NotifyMessage{});
    FAIL() << "an empty message was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sets nothing"), std::string::npos) << e.what();
  }
  try {
    (void)format_notify(ready_message("a\nWATCHDOG=1"));
    FAIL() << "a status with a newline was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("one line"), std::string::npos) << e.what();
  }
}

TEST(NotifyMessage, ParseRoundTripsAndNamesABadLine) {
  NotifyMessage m = ready_message("x=y");
  m.watchdog = true;
  const auto kv = parse_notify(format_notify(m));
  ASSERT_EQ(kv.size(), 3U);
  EXPECT_EQ(kv[0], (std::pair<std::string, std::string>{"READY", "1"}));
  EXPECT_EQ(kv[1], (std::pair<std::string, std::string>{"WATCHDOG", "1"}));
  EXPECT_EQ(kv[2], (std::pair<std::string, std::string>{"STATUS", "x=y"}));
  try {
    (void)parse_notify("READY=1\nbogus\n");
    FAIL() << "a line without '=' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'bogus'"), std::string::npos) << e.what();
  }
}

TEST(NotifySocket, PathKeepsItsNulAbstractDropsIt) {
  const NotifyAddress path = parse_notify_socket("/run/systemd/notify");
  EXPECT_STREQ(path.addr.sun_path, "/run/systemd/notify");
  EXPECT_EQ(path.length, offsetof(sockaddr_un, sun_path) + 20);  // 19 bytes + NUL
  const NotifyAddress abstract = parse_notify_socket("@sd");
  EXPECT_EQ(abstract.addr.sun_path[0], '\0');
  EXPECT_EQ(abstract.addr.sun_path[1], 's');
  EXPECT_EQ(abstract.length, offsetof(sockaddr_un, sun_path) + 3);
}

TEST(NotifySocket, EmptyRelativeAndTooLongAreRefused) {
  EXPECT_THROW((void)parse_notify_socket(""), std::invalid_argument);
  EXPECT_THROW((void)parse_notify_socket("run/notify"), std::invalid_argument);
  // sun_path is 108 bytes on Linux: 107 characters and the NUL fit, 108 do not.
  EXPECT_NO_THROW((void)parse_notify_socket("/" + std::string(106, 'a')));
  EXPECT_THROW((void)parse_notify_socket("/" + std::string(107, 'a')), std::invalid_argument);
  EXPECT_NO_THROW((void)parse_notify_socket("@" + std::string(107, 'a')));
  EXPECT_THROW((void)parse_notify_socket("@" + std::string(108, 'a')), std::invalid_argument);
}

TEST(WatchdogInterval, HalfTheTimeoutForThisProcessOnly) {
  EXPECT_EQ(watchdog_ping_interval_ns(nullptr, nullptr, 42), 0);
  EXPECT_EQ(watchdog_ping_interval_ns("2000000", nullptr, 42), 1'000'000'000);
  EXPECT_EQ(watchdog_ping_interval_ns("2000000", "42", 42), 1'000'000'000);
  EXPECT_EQ(watchdog_ping_interval_ns("2000000", "43", 42), 0);
  EXPECT_EQ(watchdog_ping_interval_ns("1", nullptr, 42), 500);
}

TEST(WatchdogInterval, NonNumbersAreRefusedNamingTheVariable) {
  for (const char* bad : {"", "0", "-5", "2s", "1e6"}) {
    try {
      (void)watchdog_ping_interval_ns(bad, nullptr, 1);
      ADD_FAILURE() << "WATCHDOG_USEC='" << bad << "' was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("WATCHDOG_USEC"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)watchdog_ping_interval_ns("1000", "pid", 1), std::invalid_argument);
}

TEST(LoopLiveness, FirstSampleIsABaselineThenAdvancingEarnsPings) {
  LoopLiveness l(100);
  EXPECT_FALSE(l.earns_ping({10, 0}));
  EXPECT_TRUE(l.earns_ping({11, 0}));
  EXPECT_FALSE(l.earns_ping({11, 0})) << "a stalled loop earned a ping";
  EXPECT_TRUE(l.earns_ping({500, 0}));
}

TEST(LoopLiveness, MissesBeforeTheBaselineAreNotHeldAgainstTheLoop) {
  LoopLiveness l(100);
  EXPECT_FALSE(l.earns_ping({50, 7}));
  EXPECT_TRUE(l.earns_ping({51, 7}));
}

TEST(LoopLiveness, AMissWithholdsPingsForExactlyCleanCycles) {
  const std::uint64_t clean = 100;  // the control loop's: one second at 100 Hz
  for (std::uint64_t after : {std::uint64_t{1}, clean - 1, clean, clean + 1}) {
    LoopLiveness l(clean);
    (void)l.earns_ping({1000, 0});
    EXPECT_FALSE(l.earns_ping({1001, 1})) << "the cycle of the miss earned a ping";
    EXPECT_EQ(l.earns_ping({1001 + after, 1}), after >= clean) << after << " cycles after a miss";
  }
}

TEST(LoopLiveness, KeepsMissingNeverPingsAndACounterGoingBackIsAMiss) {
  LoopLiveness l(10);
  (void)l.earns_ping({0, 0});
  for (std::uint64_t c = 5; c < 200; c += 5) {
    EXPECT_FALSE(l.earns_ping({c, c})) << "cycle " << c;
  }
  LoopLiveness restarted(10);
  (void)restarted.earns_ping({500, 0});
  EXPECT_FALSE(restarted.earns_ping({3, 0}));
  EXPECT_FALSE(restarted.earns_ping({12, 0}));
  EXPECT_TRUE(restarted.earns_ping({13, 0}));
}

}  // namespace
}  // namespace fsae::deploy
