#include "sim/devices/xbus_writer.hpp"

#include <bit>
#include <cmath>

namespace fsae::sim::xbus {

void put_u8(std::string& p, std::uint8_t v) {
  p += static_cast<char>(v);
}
void put_u16(std::string& p, std::uint16_t v) {
  put_u8(p, static_cast<std::uint8_t>(v >> 8));
  put_u8(p, static_cast<std::uint8_t>(v));
}
void put_u32(std::string& p, std::uint32_t v) {
  put_u16(p, static_cast<std::uint16_t>(v >> 16));
  put_u16(p, static_cast<std::uint16_t>(v));
}

void put_real(std::string& p, double v, drivers::xsens::Precision precision) {
  using drivers::xsens::Precision;
  switch (precision) {
    case Precision::float32:
      put_u32(p, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
      return;
    case Precision::fixed12_20:
      put_u32(p,
              static_cast<std::uint32_t>(static_cast<std::int32_t>(std::llround(v * 1048576.0))));
      return;
    case Precision::fixed16_32: {
      // A 4-byte fraction, then the 2-byte signed integer part of the 2^32-scaled value.
      const std::int64_t scaled = std::llround(v * 4294967296.0);
      put_u32(p, static_cast<std::uint32_t>(scaled & 0xFFFFFFFFLL));
      put_u16(p, static_cast<std::uint16_t>(static_cast<std::int16_t>(scaled >> 32)));
      return;
    }
    case Precision::float64: {
      const auto bits = std::bit_cast<std::uint64_t>(v);
      put_u32(p, static_cast<std::uint32_t>(bits >> 32));
      put_u32(p, static_cast<std::uint32_t>(bits));
      return;
    }
  }
}

void append_frame(std::string& out, std::uint8_t mid, const std::string& payload) {
  std::string f;
  put_u8(f, 0xFA);
  put_u8(f, 0xFF);
  put_u8(f, mid);
  if (payload.size() < 0xFF) {
    put_u8(f, static_cast<std::uint8_t>(payload.size()));
  } else {
    put_u8(f, 0xFF);
    put_u16(f, static_cast<std::uint16_t>(payload.size()));
  }
  f += payload;
  unsigned sum = 0;
  for (std::size_t i = 1; i < f.size(); ++i) sum += static_cast<std::uint8_t>(f[i]);
  put_u8(f, static_cast<std::uint8_t>(-sum & 0xFFU));
  out += f;
}

}  // namespace fsae::sim::xbus
