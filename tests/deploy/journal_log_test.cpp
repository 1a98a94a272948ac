// Journal levels: under systemd every line starts with its syslog priority (sd-daemon(3)).
#include "deploy/notify/journal_log.hpp"

#include <gtest/gtest.h>
#include <spdlog/logger.h>
#include <spdlog/sinks/ostream_sink.h>

#include <memory>
#include <sstream>

namespace fsae::deploy {
namespace {

TEST(JournalLog, EachLevelCarriesItsSyslogPriority) {
  std::ostringstream out;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out);
  spdlog::logger logger("fsae-watchdog", sink);
  logger.set_level(spdlog::level::trace);
  ASSERT_TRUE(use_journal_levels(logger, true));
  logger.debug("d");
  logger.info("state off -> arming");
  logger.warn("state ready -> emergency");
  logger.error("e");
  logger.critical("c");
  EXPECT_EQ(out.str(),
            "<7>[fsae-watchdog] [debug] d\n"
            "<6>[fsae-watchdog] [info] state off -> arming\n"
            "<4>[fsae-watchdog] [warning] state ready -> emergency\n"
            "<3>[fsae-watchdog] [error] e\n"
            "<2>[fsae-watchdog] [critical] c\n");
}

TEST(JournalLog, WithoutAJournalStreamThePatternIsLeftAlone) {
  ::unsetenv("JOURNAL_STREAM");
  std::ostringstream out;
  spdlog::logger logger("x", std::make_shared<spdlog::sinks::ostream_sink_mt>(out));
  EXPECT_FALSE(use_journal_levels(logger));
  logger.info("m");
  EXPECT_EQ(out.str().rfind("<", 0), std::string::npos) << out.str();
}

}  // namespace
}  // namespace fsae::deploy
