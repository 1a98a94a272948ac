#include "drivers/xsens/xsens_commands.hpp"

#include <array>
#include <cmath>

namespace fsae::drivers::xsens {

TxFrame make_wake_up_ack() {
  return build_frame(mid::kWakeUpAck, {});
}
TxFrame make_go_to_config() {
  return build_frame(mid::kGoToConfig, {});
}
TxFrame make_go_to_measurement() {
  return build_frame(mid::kGoToMeasurement, {});
}
TxFrame make_req_did() {
  return build_frame(mid::kReqDid, {});
}
TxFrame make_reset() {
  return build_frame(mid::kReset, {});
}

TxFrame make_set_output_mode(std::uint16_t output_mode) {
  const std::array<std::uint8_t, 2> p{static_cast<std::uint8_t>(output_mode >> 8),
                                      static_cast<std::uint8_t>(output_mode)};
  return build_frame(mid::kSetOutputMode, p);
}

TxFrame make_set_output_settings(std::uint32_t output_settings) {
  const std::array<std::uint8_t, 4> p{static_cast<std::uint8_t>(output_settings >> 24),
                                      static_cast<std::uint8_t>(output_settings >> 16),
                                      static_cast<std::uint8_t>(output_settings >> 8),
                                      static_cast<std::uint8_t>(output_settings)};
  return build_frame(mid::kSetOutputSettings, p);
}

TxFrame make_set_period(std::uint16_t period_ticks) {
  const std::array<std::uint8_t, 2> p{static_cast<std::uint8_t>(period_ticks >> 8),
                                      static_cast<std::uint8_t>(period_ticks)};
  return build_frame(mid::kSetPeriod, p);
}

TxFrame make_set_output_configuration(std::span<const OutputRequest> outputs) {
  std::array<std::uint8_t, kMaxOutputs * 4> p{};
  std::size_t n = 0;
  for (std::size_t i = 0; i < outputs.size() && i < kMaxOutputs; ++i) {
    p[n++] = static_cast<std::uint8_t>(outputs[i].data_id >> 8);
    p[n++] = static_cast<std::uint8_t>(outputs[i].data_id);
    p[n++] = static_cast<std::uint8_t>(outputs[i].rate_hz >> 8);
    p[n++] = static_cast<std::uint8_t>(outputs[i].rate_hz);
  }
  return build_frame(mid::kSetOutputConfiguration, std::span<const std::uint8_t>(p.data(), n));
}

TxFrame make_set_baudrate(std::uint8_t code) {
  const std::array<std::uint8_t, 1> p{code};
  return build_frame(mid::kSetBaudrate, p);
}

std::optional<std::uint16_t> legacy_period_ticks(double rate_hz) noexcept {
  // Above 512 Hz the rounded period could still come out at 225 ticks: refuse it outright.
  if (!(rate_hz > 0) || rate_hz > kLegacyPeriodTickHz / kLegacyMinPeriodTicks) return std::nullopt;
  const double ticks = std::round(kLegacyPeriodTickHz / rate_hz);
  if (ticks < kLegacyMinPeriodTicks || ticks > 65535) return std::nullopt;
  return static_cast<std::uint16_t>(ticks);
}

std::optional<std::uint8_t> baud_code(int baud) noexcept {
  switch (baud) {
    case 921600:
      return 0x80;
    case 460800:
      return 0x00;
    case 230400:
      return 0x01;
    case 115200:
      return 0x02;
    case 76800:
      return 0x03;
    case 57600:
      return 0x04;
    case 38400:
      return 0x05;
    case 28800:
      return 0x06;
    case 19200:
      return 0x07;
    case 14400:
      return 0x08;
    case 9600:
      return 0x09;
    case 4800:
      return 0x0B;
    default:
      return std::nullopt;
  }
}

}  // namespace fsae::drivers::xsens
