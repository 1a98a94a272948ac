#include "rt/rt_log.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <memory>
#include <sstream>

#include "rt/alloc_guard.hpp"
#include "rt/rt_log_drain.hpp"

namespace fsae::rt {
namespace {

TEST(RtLog, FormatsNumericArgumentsOfEveryKind) {
  RtLog log;
  ASSERT_TRUE(log.try_log(LogLevel::info, "a={} b={} c={:.2f} d={}", -3, 7U, 2.5, true));
  RtLogRecord r;
  ASSERT_TRUE(log.try_pop(r));
  EXPECT_EQ(r.level, LogLevel::info);
  EXPECT_EQ(format_rt_log_message(r), "a=-3 b=7 c=2.50 d=1");
  EXPECT_FALSE(log.try_pop(r));
}

TEST(RtLog, BadFormatIsReportedNotThrown) {
  RtLog log;
  ASSERT_TRUE(log.try_log(LogLevel::warn, "{} {} {}", 1));
  RtLogRecord r;
  ASSERT_TRUE(log.try_pop(r));
  EXPECT_NE(format_rt_log_message(r).find("bad RT log format"), std::string::npos);
}

TEST(RtLog, FullRingDropsAndCounts) {
  auto log = std::make_unique<RtLog>();
  for (std::size_t i = 0; i < RtLog::kCapacity; ++i) {
    ASSERT_TRUE(log->try_log(LogLevel::debug, "{}", i)) << i;
  }
  EXPECT_FALSE(log->try_log(LogLevel::debug, "one too many"));
  EXPECT_EQ(log->drops(), 1U);
}

TEST(RtLog, LoggingDoesNotAllocate) {
  auto log = std::make_unique<RtLog>();
  ASSERT_TRUE(alloc_counting_active());
  const HeapCalls before = thread_heap_calls();
  for (int i = 0; i < 100; ++i) (void)log->try_log(LogLevel::info, "cycle {} late {}", i, 1.5);
  EXPECT_EQ((thread_heap_calls() - before).total(), 0U);
}

TEST(RtLogDrain, WritesEveryRecordThroughSpdlog) {
  auto log = std::make_unique<RtLog>();
  std::ostringstream text;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(text);
  auto logger = std::make_shared<spdlog::logger>("rt_log_test", sink);
  logger->set_pattern("%l %v");
  {
    RtLogDrain drain(*log, logger, std::chrono::milliseconds(1));
    for (int i = 0; i < 50; ++i) ASSERT_TRUE(log->try_log(LogLevel::warn, "miss {}", i));
    drain.stop();
  }
  const std::string out = text.str();
  EXPECT_NE(out.find("warning [t="), std::string::npos) << out;
  EXPECT_NE(out.find("miss 0"), std::string::npos);
  EXPECT_NE(out.find("miss 49"), std::string::npos);
}

TEST(RtLogDrain, ReportsDrops) {
  auto log = std::make_unique<RtLog>();
  for (std::size_t i = 0; i <= RtLog::kCapacity; ++i) (void)log->try_log(LogLevel::info, "x");
  std::ostringstream text;
  auto logger = std::make_shared<spdlog::logger>(
      "rt_log_drops", std::make_shared<spdlog::sinks::ostream_sink_mt>(text));
  { RtLogDrain drain(*log, logger, std::chrono::milliseconds(1)); }
  EXPECT_NE(text.str().find("1 records dropped"), std::string::npos) << text.str();
}

}  // namespace
}  // namespace fsae::rt
