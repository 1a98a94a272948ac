#include "drivers/reader/mtk_configure.hpp"

#include <array>
#include <type_traits>

#include "drivers/nmea/pmtk.hpp"
#include "drivers/reader/read_until.hpp"
#include "rt/clock.hpp"

namespace fsae::drivers {

MtkConfigureResult configure_mtk_rate_blocking(StreamLink& link, nmea::Parser& parser,
                                               int interval_ms, int reply_timeout_ms,
                                               int attempts) {
  MtkConfigureResult result;
  const auto command = nmea::pmtk220_update_interval(interval_ms);
  if (!command) {
    result.error = link.name() + ": PMTK220 interval " + std::to_string(interval_ms) +
                   " ms is outside 100..10000 ms";
    return result;
  }
  const std::string_view text = command->view();
  std::array<std::uint8_t, 512> buf{};
  for (result.attempts = 1; result.attempts <= attempts; ++result.attempts) {
    if (!link.open_blocking() ||
        !link.write_all_blocking({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()},
                                 reply_timeout_ms)) {
      result.error = link.name() + ": cannot send PMTK220: " + link.last_error();
      return result;
    }
    const std::int64_t deadline =
        rt::monotonic_now_ns() + static_cast<std::int64_t>(reply_timeout_ms) * 1'000'000;
    nmea::AckFlag flag = nmea::AckFlag::invalid;
    const bool answered = read_until_blocking(link, parser, buf, deadline, [&](const auto& m) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, nmea::PmtkAck>) {
        if (m.command == 220) {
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
      // A definite refusal will not change on a retry.
      result.error = link.name() + ": PMTK220," + std::to_string(interval_ms) +
                     " refused: " + nmea::to_string(flag);
      return result;
    }
  }
  --result.attempts;
  result.error = link.name() + ": no $PMTK001 for PMTK220 within " +
                 std::to_string(reply_timeout_ms) + " ms (" + std::to_string(result.attempts) +
                 " attempts)";
  return result;
}

}  // namespace fsae::drivers
