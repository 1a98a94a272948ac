#include "drivers/reader/xsens_configure.hpp"

#include <array>
#include <type_traits>

#include "drivers/reader/read_until.hpp"
#include "rt/clock.hpp"

namespace fsae::drivers {

XsensConfigureResult configure_xsens_blocking(StreamLink& link, xsens::XsensParser& parser,
                                              xsens::XsensConfigurator& configurator,
                                              const xsens::XsensDeviceSetup& setup) {
  XsensConfigureResult result;
  if (!link.open_blocking()) {
    result.error = link.name() + ": cannot open: " + link.last_error();
    return result;
  }
  std::array<std::uint8_t, 1024> buf{};
  configurator.start(rt::monotonic_now_ns());
  while (!configurator.done() && !configurator.failed()) {
    const std::int64_t now = rt::monotonic_now_ns();
    while (const auto frame = configurator.poll(now)) {
      if (!link.write_all_blocking(frame->span(), 500)) {
        const char* what = xsens::mid_name(frame->mid);
        result.error = link.name() + ": cannot send " +
                       (what ? std::string(what) : "MID " + std::to_string(frame->mid)) + ": " +
                       link.last_error();
        return result;
      }
    }
    if (configurator.done() || configurator.failed()) break;
    // Wait for a reply until the configurator's timeout for it; it then retries or fails.
    const std::int64_t deadline = configurator.deadline_ns().value_or(now + 10'000'000);
    read_until_blocking(link, parser, buf, deadline, [&](const auto& message) {
      if constexpr (std::is_same_v<std::decay_t<decltype(message)>, xsens::XsensReply>) {
        configurator.on_reply(message, rt::monotonic_now_ns());
        return true;  // the configurator may have a next step to send
      }
      return false;
    });
  }
  if (configurator.failed()) {
    result.error = configurator.error();
    return result;
  }
  if (setup.mode == xsens::XsensMode::legacy) parser.set_legacy_output(setup.legacy);
  result.ok = true;
  result.device_id = configurator.device_id();
  return result;
}

}  // namespace fsae::drivers
