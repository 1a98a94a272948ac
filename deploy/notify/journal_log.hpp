#pragma once
// Logs with levels in the journal. Under systemd stderr is a journal stream ($JOURNAL_STREAM
// set) and a line that starts with "<N>" gets syslog priority N (sd-daemon(3),
// SyslogLevelPrefix= defaults to yes), so `journalctl -p warning` finds warnings. The journal
// stamps each line itself, so the pattern drops spdlog's time.

#include <spdlog/logger.h>

namespace fsae::deploy {

// syslog(3) priority of an spdlog level: trace/debug 7, info 6, warn 4, err 3, critical 2.
[[nodiscard]] int syslog_priority(spdlog::level::level_enum level) noexcept;

// Gives `logger` the journal's pattern ("<N>[name] [level] message") when $JOURNAL_STREAM is
// set (or `force`), else leaves it alone. True when it did.
bool use_journal_levels(spdlog::logger& logger, bool force = false);

}  // namespace fsae::deploy
