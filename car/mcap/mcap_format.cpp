#include "car/mcap/mcap_format.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace fsae::mcap {
namespace {

// Slicing by 4 bytes: the export checksums every byte three times (chunk, data section, and the
// reader's check), so a byte-at-a-time table would be a visible share of the run time.
constexpr std::array<std::array<std::uint32_t, 256>, 4> make_tables() {
  std::array<std::array<std::uint32_t, 256>, 4> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1U) != 0 ? 0xEDB88320U ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i) {
    for (std::size_t s = 1; s < 4; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFU];
  }
  return t;
}
constexpr auto kTables = make_tables();

}  // namespace

std::uint32_t crc32(std::uint32_t crc, std::span<const std::uint8_t> bytes) noexcept {
  std::uint32_t c = ~crc;
  std::size_t i = 0;
  for (; i + 4 <= bytes.size(); i += 4) {
    c ^= static_cast<std::uint32_t>(bytes[i]) | static_cast<std::uint32_t>(bytes[i + 1]) << 8 |
         static_cast<std::uint32_t>(bytes[i + 2]) << 16 |
         static_cast<std::uint32_t>(bytes[i + 3]) << 24;
    c = kTables[3][c & 0xFFU] ^ kTables[2][(c >> 8) & 0xFFU] ^ kTables[1][(c >> 16) & 0xFFU] ^
        kTables[0][c >> 24];
  }
  for (; i < bytes.size(); ++i) c = kTables[0][(c ^ bytes[i]) & 0xFFU] ^ (c >> 8);
  return ~c;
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
