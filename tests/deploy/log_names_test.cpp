// Logs name states, trip reasons and causes (issue 15 item 6): the watchdog's RT log line is
// formatted on the drain thread through RtNamed, and reads as words.
#include <gtest/gtest.h>

#include <string>

#include "rt/rt_log.hpp"
#include "safety/supervisor.hpp"
#include "safety/trip_reason.hpp"

namespace fsae {
namespace {

std::string state_name(std::uint64_t v) {
  return safety::to_string(static_cast<safety::State>(v));
}
std::string causes_name(std::uint64_t v) {
  return safety::cause_names(static_cast<safety::CauseSet>(v));
}

TEST(LogNames, RtNamedIsFormattedByTheDrainNotTheRtSide) {
  rt::RtLog log;
  ASSERT_TRUE(log.try_log(rt::LogLevel::warn, "state {} -> {} (causes {}, n {})",
                          rt::RtNamed{2, state_name}, rt::RtNamed{4, state_name},
                          rt::RtNamed{0x6, causes_name}, 7));
  rt::RtLogRecord record;
  ASSERT_TRUE(log.try_pop(record));
  EXPECT_EQ(rt::format_rt_log_message(record),
            "state ready -> emergency (causes base_stop|base_link_lost, n 7)");
}

TEST(LogNames, AnUnnamedValueStillPrintsItsNumber) {
  rt::RtLog log;
  ASSERT_TRUE(log.try_log(rt::LogLevel::info, "x {}", rt::RtNamed{9, nullptr}));
  rt::RtLogRecord record;
  ASSERT_TRUE(log.try_pop(record));
  EXPECT_EQ(rt::format_rt_log_message(record), "x 9");
  EXPECT_EQ(state_name(200), "unknown");
}

}  // namespace
}  // namespace fsae
