#pragma once
// Builders for every frame the host sends (protocols.md §2.2, §2.7). Pure; no allocation.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "drivers/xsens/xbus.hpp"

namespace fsae::drivers::xsens {

// One SetOutputConfiguration entry: data ID (with frame and precision bits) and rate.
struct OutputRequest {
  std::uint16_t data_id = 0;
  std::uint16_t rate_hz = 0;  // kEveryPacket for counters and status
  friend bool operator==(const OutputRequest&, const OutputRequest&) = default;
};
// "With every packet" (protocols.md §2.2: 0xFFFF, or 0 on some firmware).
inline constexpr std::uint16_t kEveryPacket = 0xFFFF;
inline constexpr std::size_t kMaxOutputs = 32;  // the device accepts at most 32 entries

// SetPeriod counts in 1/115200 s: 1152 = 100 Hz, minimum 225 = 512 Hz (protocols.md §2.2).
inline constexpr double kLegacyPeriodTickHz = 115200.0;
inline constexpr std::uint16_t kLegacyMinPeriodTicks = 225;

[[nodiscard]] TxFrame make_wake_up_ack();
[[nodiscard]] TxFrame make_go_to_config();
[[nodiscard]] TxFrame make_go_to_measurement();
[[nodiscard]] TxFrame make_req_did();
[[nodiscard]] TxFrame make_reset();
[[nodiscard]] TxFrame make_set_output_mode(std::uint16_t output_mode);
[[nodiscard]] TxFrame make_set_output_settings(std::uint32_t output_settings);
[[nodiscard]] TxFrame make_set_period(std::uint16_t period_ticks);
// Precondition: outputs.size() <= kMaxOutputs (extra entries are dropped).
[[nodiscard]] TxFrame make_set_output_configuration(std::span<const OutputRequest> outputs);
[[nodiscard]] TxFrame make_set_baudrate(std::uint8_t baud_code);

// The SetPeriod value for a rate, or nullopt outside 115200/65535 Hz .. 512 Hz.
[[nodiscard]] std::optional<std::uint16_t> legacy_period_ticks(double rate_hz) noexcept;
// The SetBaudrate code for a baud rate (protocols.md §2.2), or nullopt if it has none.
[[nodiscard]] std::optional<std::uint8_t> baud_code(int baud) noexcept;

}  // namespace fsae::drivers::xsens
