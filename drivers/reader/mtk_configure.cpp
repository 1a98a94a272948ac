#include "drivers/reader/mtk_configure.hpp"

#include <array>
#include <type_traits>

#include "drivers/reader/read_until.hpp"
#include "rt/clock.hpp"

namespace fsae::drivers {
namespace {

// Sends one PMTK command until its $PMTK001 comes (or `attempts` sends went unanswered). A
// definite refusal is final: it will not change on a retry.
MtkConfigureResult command_blocking(StreamLink& link, nmea::Parser& parser,
                                    const nmea::PmtkCommand& command, int number,
                                    const std::string& what, int reply_timeout_ms, int attempts) {
  MtkConfigureResult result;
  const std::string_view text = command.view();
  std::array<std::uint8_t, 512> buf{};
  for (result.attempts = 1; result.attempts <= attempts; ++result.attempts) {
    if (!link.open_blocking() ||
        !link.write_all_blocking({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
                                 reply_timeout_ms)) {
      result.error =
          link.name() + ": cannot send PMTK" + std::to_string(number) + ": " + link.last_error();
      return result;
    }
    const std::int64_t deadline =
        rt::monotonic_now_ns() + static_cast<std::int64_t>(reply_timeout_ms) * 1'000'000;
    nmea::AckFlag flag = nmea::AckFlag::invalid;
    const bool answered = read_until_blocking(link, parser, buf, deadline, [&](const auto& m) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, nmea::PmtkAck>) {
        if (m.command == number) {
          flag = m.flag;
          return true;
        }
      }
      return false;
    });
    if (answered && flag == nmea::AckFlag::success) {
      result.ok = true;
      return result;
    }
    if (answered) {
      result.error = link.name() + ": " + what + " refused: " + nmea::to_string(flag);
      return result;
    }
  }
  --result.attempts;
  result.error = link.name() + ": no $PMTK001 for PMTK" + std::to_string(number) + " within " +
                 std::to_string(reply_timeout_ms) + " ms (" + std::to_string(result.attempts) +
                 " attempts)";
  return result;
}

}  // namespace

MtkConfigureResult configure_mtk_rate_blocking(StreamLink& link, nmea::Parser& parser,
                                               int interval_ms, int reply_timeout_ms,
                                               int attempts) {
  const auto command = nmea::pmtk220_update_interval(interval_ms);
  if (!command) {
    MtkConfigureResult result;
    result.error = link.name() + ": PMTK220 interval " + std::to_string(interval_ms) +
                   " ms is outside 100..10000 ms";
    return result;
  }
  return command_blocking(link, parser, *command, 220, "PMTK220," + std::to_string(interval_ms),
                          reply_timeout_ms, attempts);
}

MtkConfigureResult configure_mtk_sentences_blocking(StreamLink& link, nmea::Parser& parser,
                                                    const nmea::SentenceRates& rates,
                                                    int reply_timeout_ms, int attempts) {
  const auto command = nmea::pmtk314_sentence_output(rates);
  if (!command) {
    MtkConfigureResult result;
    result.error = link.name() + ": PMTK314 divisors must be 0..5";
    return result;
  }
  return command_blocking(link, parser, *command, 314, "PMTK314", reply_timeout_ms, attempts);
}

nmea::SentenceRates epoch_sentence_rates() noexcept {
  nmea::SentenceRates r;
  r.rmc = 1;
  r.gga = 1;
  r.gst = 1;
  return r;
}

}  // namespace fsae::drivers
