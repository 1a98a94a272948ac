#pragma once
// Builders for host → sensor commands 0x2010 (protocols.md §1.7): a 24-byte big-endian header and
// a little-endian payload `u16 command ID, u16 reserved (0, as the SDK writes), fields...`.
// Time is an argument: the header carries `now_unix_ns` as NTP64.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/ibeo/ibeo_wire.hpp"

namespace fsae::drivers::ibeo {

// Parameter indices (protocols.md §1.7).
namespace parameter {
inline constexpr std::uint16_t kDataOutputFlags = 0x1012;  // active-low output enables
inline constexpr std::uint16_t kStartAngle = 0x1100;       // angle ticks (1/32°)
inline constexpr std::uint16_t kEndAngle = 0x1101;
inline constexpr std::uint16_t kScanFrequency = 0x1102;  // 1/256 Hz
inline constexpr std::uint16_t kSyncAngleOffset = 0x1103;
inline constexpr std::uint16_t kAngularResolutionType = 0x1104;
inline constexpr std::uint16_t kAngleTicksPerRotation = 0x1105;  // read-only
}  // namespace parameter

// The three scan frequencies the Lux accepts, as parameter 0x1102 values in 1/256 Hz.
enum class ScanFrequency : std::uint32_t {
  hz_12_5 = 3200,
  hz_25 = 6400,
  hz_50 = 12800,
};

struct IbeoCommandFrame {
  static constexpr std::size_t kMaxBytes = kHeaderBytes + 10;  // SetParameter is the largest
  std::array<std::uint8_t, kMaxBytes> bytes{};
  std::size_t size = 0;
  [[nodiscard]] std::span<const std::uint8_t> view() const noexcept { return {bytes.data(), size}; }
};

[[nodiscard]] IbeoCommandFrame make_start_measure(std::int64_t now_unix_ns,
                                                  std::uint8_t device_id = 0);
[[nodiscard]] IbeoCommandFrame make_stop_measure(std::int64_t now_unix_ns,
                                                 std::uint8_t device_id = 0);
[[nodiscard]] IbeoCommandFrame make_get_status(std::int64_t now_unix_ns,
                                               std::uint8_t device_id = 0);
[[nodiscard]] IbeoCommandFrame make_get_parameter(std::uint16_t index, std::int64_t now_unix_ns,
                                                  std::uint8_t device_id = 0);
[[nodiscard]] IbeoCommandFrame make_set_parameter(std::uint16_t index, std::uint32_t value,
                                                  std::int64_t now_unix_ns,
                                                  std::uint8_t device_id = 0);
[[nodiscard]] IbeoCommandFrame make_set_scan_frequency(ScanFrequency frequency,
                                                       std::int64_t now_unix_ns,
                                                       std::uint8_t device_id = 0);

}  // namespace fsae::drivers::ibeo
