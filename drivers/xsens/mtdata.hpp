#pragma once
// Payload decoders for legacy MTData (0x32) and MTData2 (0x36). Pure, allocation-free; each
// returns nullptr on success or a static reason when the payload is malformed.

#include <cstddef>
#include <cstdint>
#include <span>

#include "drivers/xsens/xsens_messages.hpp"

namespace fsae::drivers::xsens {

// Where each block sits in a legacy MTData payload for one OutputMode/OutputSettings pair.
// An offset of -1 means the block is absent.
struct LegacyLayout {
  const char* unsupported = nullptr;  // why this configuration cannot be decoded, or nullptr
  std::size_t payload_bytes = 0;
  Precision precision = Precision::float32;
  CoordinateFrame frame = CoordinateFrame::nwu;
  int temperature = -1;
  int accel = -1;
  int gyro = -1;
  int mag = -1;
  int quaternion = -1;
  int euler = -1;
  int matrix = -1;
  int status = -1;
  int sample_counter = -1;
};

// Layout order (protocols.md §2.3): temperature, acc, gyr, mag, orientation, auxiliary,
// position, velocity, status, sample counter, UTC. Raw mode and format 0b11 are unsupported.
[[nodiscard]] LegacyLayout legacy_layout(const LegacyOutputConfig& config) noexcept;

[[nodiscard]] const char* decode_legacy_mtdata(std::span<const std::uint8_t> payload,
                                               const LegacyLayout& layout, XsensData& out) noexcept;

// Walks the packet list; unknown data IDs are skipped by their size byte and counted in
// out.unknown_packets.
[[nodiscard]] const char* decode_mtdata2(std::span<const std::uint8_t> payload,
                                         XsensData& out) noexcept;

// Bytes one value takes at a precision: 4, 4, 6, 8.
[[nodiscard]] constexpr std::size_t value_bytes(Precision p) noexcept {
  return p == Precision::fixed16_32 ? 6 : p == Precision::float64 ? 8 : 4;
}

// One big-endian real at a precision. Fixed 12.20: signed 32-bit / 2^20. Fixed 16.32: a 4-byte
// fraction then a 2-byte signed integer part (protocols.md §2.4).
[[nodiscard]] double read_real(const std::uint8_t* p, Precision precision) noexcept;

}  // namespace fsae::drivers::xsens
