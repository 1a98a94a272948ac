#include "car/mcap/mcap_format.hpp"

#include <zlib.h>

#include <array>
#include <stdexcept>
#include <string>

namespace fsae::mcap {
std::uint32_t crc32(std::uint32_t crc, std::span<const std::uint8_t> bytes) noexcept {
  // zlib's: the same polynomial and conditioning as MCAP's, and several times faster than a
  // byte table (each byte of an export is checksummed at least once, and read back again).
  return static_cast<std::uint32_t>(::crc32_z(crc, bytes.data(), bytes.size()));
}

std::uint32_t crc32_combine(std::uint32_t first, std::uint32_t second,
                            std::uint64_t second_bytes) noexcept {
  return static_cast<std::uint32_t>(
      ::crc32_combine(first, second, static_cast<z_off_t>(second_bytes)));
}

void put_u8(std::vector<std::uint8_t>& out, std::uint8_t v) {
  out.push_back(v);
}
void put_u16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}
void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}
void put_bytes(std::vector<std::uint8_t>& out, std::span<const std::uint8_t> bytes) {
  out.insert(out.end(), bytes.begin(), bytes.end());
}
void put_string(std::vector<std::uint8_t>& out, std::string_view s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}
void patch_u64(std::vector<std::uint8_t>& out, std::size_t at, std::uint64_t v) {
  for (std::size_t k = 0; k < 8; ++k) out[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}

std::span<const std::uint8_t> Cursor::take(std::size_t n) {
  if (n > left()) {
    throw std::runtime_error(std::string(what_) + ": record ends inside a field (" +
                             std::to_string(n) + " bytes wanted, " + std::to_string(left()) +
                             " left)");
  }
  const std::span<const std::uint8_t> s = bytes_.subspan(at_, n);
  at_ += n;
  return s;
}
std::uint8_t Cursor::u8() {
  return take(1)[0];
}
std::uint16_t Cursor::u16() {
  const auto b = take(2);
  return static_cast<std::uint16_t>(b[0] | b[1] << 8);
}
std::uint32_t Cursor::u32() {
  const auto b = take(4);
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(b[k]) << (8 * k);
  return v;
}
std::uint64_t Cursor::u64() {
  const auto b = take(8);
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < 8; ++k) v |= static_cast<std::uint64_t>(b[k]) << (8 * k);
  return v;
}
std::string_view Cursor::string() {
  const auto b = take(u32());
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

}  // namespace fsae::mcap
