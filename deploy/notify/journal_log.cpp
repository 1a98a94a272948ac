#include "deploy/notify/journal_log.hpp"

#include <spdlog/pattern_formatter.h>

#include <cstdlib>
#include <memory>

namespace fsae::deploy {
namespace {

// "%*" in the pattern: the "<N>" prefix of the record's level.
class PriorityFlag final : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& msg, const std::tm&,
              spdlog::memory_buf_t& dest) override {
    // Priorities are one digit (0..7).
    const char prefix[3] = {'<', static_cast<char>('0' + syslog_priority(msg.level)), '>'};
    dest.append(prefix, prefix + 3);
  }
  [[nodiscard]] std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<PriorityFlag>();
  }
};

}  // namespace

int syslog_priority(spdlog::level::level_enum level) noexcept {
  switch (level) {
    case spdlog::level::trace:
    case spdlog::level::debug:
      return 7;
    case spdlog::level::info:
      return 6;
    case spdlog::level::warn:
      return 4;
    case spdlog::level::err:
      return 3;
    case spdlog::level::critical:
      return 2;
    case spdlog::level::off:
    case spdlog::level::n_levels:
      break;
  }
  return 6;
}

bool use_journal_levels(spdlog::logger& logger, bool force) {
  if (!force && std::getenv("JOURNAL_STREAM") == nullptr) return false;
  auto formatter = std::make_unique<spdlog::pattern_formatter>();
  formatter->add_flag<PriorityFlag>('*').set_pattern("%*[%n] [%l] %v");
  logger.set_formatter(std::move(formatter));
  return true;
}

}  // namespace fsae::deploy
