#pragma once
// Payload decoders, one per data type. Each takes the parsed header and exactly the payload bytes
// and fills a caller-owned message; it returns nullptr on success or a static reason string.
// No allocation, no state: the framing parser and tests call them directly.

#include <cstdint>
#include <span>

#include "drivers/ibeo/ibeo_messages.hpp"

namespace fsae::drivers::ibeo {

inline constexpr std::size_t kScanHeaderBytes = 44;  // protocols.md §1.4
inline constexpr std::size_t kScanPointBytes = 10;
inline constexpr std::size_t kObjectListHeaderBytes = 10;  // NTP64 + u16 count (§1.6)
inline constexpr std::size_t kObjectBaseBytes = 58;
inline constexpr std::size_t kContourPointBytes = 4;
inline constexpr std::size_t kErrorWarningBytes = 16;  // §1.7

// Angle ticks to radians in (−π, π], using the scan's own ticks per rotation (> 0);
// |ticks| < 2^30 (wire values are i16).
[[nodiscard]] float ticks_to_rad(std::int32_t ticks, std::uint16_t ticks_per_rotation) noexcept;

[[nodiscard]] const char* decode_scan(const IbeoHeader& header,
                                      std::span<const std::uint8_t> payload, IbeoScan& out);
[[nodiscard]] const char* decode_objects(const IbeoHeader& header,
                                         std::span<const std::uint8_t> payload,
                                         IbeoObjectList& out);
[[nodiscard]] const char* decode_error_warning(const IbeoHeader& header,
                                               std::span<const std::uint8_t> payload,
                                               IbeoErrorWarning& out);
[[nodiscard]] const char* decode_command_reply(const IbeoHeader& header,
                                               std::span<const std::uint8_t> payload,
                                               IbeoCommandReply& out);

}  // namespace fsae::drivers::ibeo
