#include "drivers/reader/ibeo_configure.hpp"

#include <time.h>

#include <array>
#include <type_traits>

#include "drivers/reader/read_until.hpp"
#include "rt/clock.hpp"

namespace fsae::drivers {
namespace {

// The command header's NTP time is wall-clock time (protocols.md §1.2).
std::int64_t unix_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * rt::kNsPerSec + ts.tv_nsec;
}

// Sends one command until its reply comes (or `attempts` sends went unanswered). An error
// reply is final: the sensor understood and refused, a retry would be refused again.
bool command_blocking(StreamLink& link, ibeo::IbeoParser& parser,
                      const ibeo::IbeoCommandFrame& frame, std::uint16_t command_id,
                      const char* what, int reply_timeout_ms, int attempts, std::string& error) {
  std::array<std::uint8_t, 4096> buf{};
  for (int attempt = 1; attempt <= attempts; ++attempt) {
    if (!link.open_blocking() || !link.write_all_blocking(frame.view(), reply_timeout_ms)) {
      error = link.name() + ": cannot send " + what + ": " + link.last_error();
      return false;
    }
    bool failed = false;
    const std::int64_t deadline =
        rt::monotonic_now_ns() + static_cast<std::int64_t>(reply_timeout_ms) * 1'000'000;
    const bool answered = read_until_blocking(link, parser, buf, deadline, [&](const auto& m) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, ibeo::IbeoCommandReply>) {
        if (m.command_id == command_id) {
          failed = m.failed;
          return true;
        }
      }
      return false;
    });
    if (answered && !failed) return true;
    if (answered) {
      error = link.name() + ": " + what + " refused (error bit set in the reply)";
      return false;
    }
  }
  error = link.name() + ": no reply to " + what + " within " + std::to_string(reply_timeout_ms) +
          " ms (" + std::to_string(attempts) + (attempts == 1 ? " attempt)" : " attempts)");
  return false;
}

}  // namespace

std::optional<ibeo::ScanFrequency> scan_frequency_from_hz(double hz) noexcept {
  if (hz == 12.5) return ibeo::ScanFrequency::hz_12_5;
  if (hz == 25.0) return ibeo::ScanFrequency::hz_25;
  if (hz == 50.0) return ibeo::ScanFrequency::hz_50;
  return std::nullopt;
}

IbeoStartResult start_ibeo_blocking(StreamLink& link, ibeo::IbeoParser& parser,
                                    ibeo::ScanFrequency frequency, int reply_timeout_ms,
                                    int attempts) {
  IbeoStartResult result;
  result.ok =
      command_blocking(link, parser, ibeo::make_set_scan_frequency(frequency, unix_now_ns()),
                       ibeo::command_id::kSetParameter, "SetParameter(scan frequency)",
                       reply_timeout_ms, attempts, result.error) &&
      command_blocking(link, parser, ibeo::make_start_measure(unix_now_ns()),
                       ibeo::command_id::kStartMeasure, "StartMeasure", reply_timeout_ms, attempts,
                       result.error);
  return result;
}

}  // namespace fsae::drivers
