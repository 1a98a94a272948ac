#pragma once
// The MCAP container's constants and primitive encodings, as the specification states them
// (mcap.dev/spec, major version 0): the magic, the record opcodes, little-endian integers,
// u32-length-prefixed strings, and the CRC32 (IEEE 802.3, reflected, the zlib/PNG one) that
// chunks, the data section and the summary carry. Shared by the writer and the reader.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace fsae::mcap {

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': at the start and at the end of every file.
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Op : std::uint8_t {
  header = 0x01,
  footer = 0x02,
  schema = 0x03,
  channel = 0x04,
  message = 0x05,
  chunk = 0x06,
  message_index = 0x07,
  chunk_index = 0x08,
  attachment = 0x09,
  attachment_index = 0x0A,
  statistics = 0x0B,
  metadata = 0x0C,
  metadata_index = 0x0D,
  summary_offset = 0x0E,
  data_end = 0x0F,
};

// A record is opcode (1 byte) + content length (u64) + content.
inline constexpr std::size_t kRecordPrefixBytes = 9;
// Footer content: summary_start u64, summary_offset_start u64, summary_crc u32.
inline constexpr std::size_t kFooterContentBytes = 20;

// CRC32 continued over `bytes` from a previous value (0 to start).
[[nodiscard]] std::uint32_t crc32(std::uint32_t crc, std::span<const std::uint8_t> bytes) noexcept;
// The CRC32 of A then B from the CRC32s of A and of B (B's length given): the writer checksums
// a chunk's records once, for the chunk and for the data section both.
[[nodiscard]] std::uint32_t crc32_combine(std::uint32_t first, std::uint32_t second,
                                          std::uint64_t second_bytes) noexcept;

// Appending little-endian fields to a buffer (the writer builds records in memory).
void put_u8(std::vector<std::uint8_t>& out, std::uint8_t v);
void put_u16(std::vector<std::uint8_t>& out, std::uint16_t v);
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v);
void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v);
void put_bytes(std::vector<std::uint8_t>& out, std::span<const std::uint8_t> bytes);
void put_string(std::vector<std::uint8_t>& out, std::string_view s);  // u32 length + bytes
// Overwrites 8 bytes at `at` (a length known only once its content is built).
void patch_u64(std::vector<std::uint8_t>& out, std::size_t at, std::uint64_t v);

// Reading little-endian fields from a record's content; each throws std::runtime_error
// ("<what>: record ends inside a field") when the content is too short, so a corrupt length
// is named rather than read past.
class Cursor {
 public:
  Cursor(std::span<const std::uint8_t> bytes, std::string_view what) noexcept
      : bytes_(bytes), what_(what) {}
  std::uint8_t u8();
  std::uint16_t u16();
  std::uint32_t u32();
  std::uint64_t u64();
  std::string_view string();
  std::span<const std::uint8_t> take(std::size_t n);
  [[nodiscard]] std::size_t left() const noexcept { return bytes_.size() - at_; }
  [[nodiscard]] std::size_t at() const noexcept { return at_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::string_view what_;
  std::size_t at_ = 0;
};

}  // namespace fsae::mcap
