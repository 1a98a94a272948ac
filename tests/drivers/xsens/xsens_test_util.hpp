#pragma once
// Test-side encoders, written independently of the driver: the checksum here is computed as
// "whatever brings the byte sum after the preamble to a multiple of 256" (protocols.md §2.1).

#include <bit>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "drivers/xsens/xsens_parser.hpp"

namespace fsae::drivers::xsens::test {

using Bytes = std::vector<std::uint8_t>;

inline void put16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
}
inline void put32(Bytes& b, std::uint32_t v) {
  put16(b, static_cast<std::uint16_t>(v >> 16));
  put16(b, static_cast<std::uint16_t>(v & 0xFFFF));
}
inline void put_f32(Bytes& b, float v) {
  put32(b, std::bit_cast<std::uint32_t>(v));
}
inline void put_f64(Bytes& b, double v) {
  const auto u = std::bit_cast<std::uint64_t>(v);
  put32(b, static_cast<std::uint32_t>(u >> 32));
  put32(b, static_cast<std::uint32_t>(u & 0xFFFFFFFF));
}
inline void put_fixed1220(Bytes& b, double v) {
  put32(b, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::llround(v * 1048576.0))));
}
inline void put_fixed1632(Bytes& b, double v) {
  const std::int64_t x = std::llround(v * 4294967296.0);
  put32(b, static_cast<std::uint32_t>(static_cast<std::uint64_t>(x) & 0xFFFFFFFFU));
  put16(b, static_cast<std::uint16_t>(static_cast<std::uint64_t>(x >> 32) & 0xFFFFU));
}
// One real at precision 0..3 (float32, 12.20, 16.32, float64).
inline void put_real(Bytes& b, int precision, double v) {
  switch (precision) {
    case 0:
      put_f32(b, static_cast<float>(v));
      break;
    case 1:
      put_fixed1220(b, v);
      break;
    case 2:
      put_fixed1632(b, v);
      break;
    default:
      put_f64(b, v);
      break;
  }
}

// A whole frame, with the extended length form when the payload exceeds 254 bytes or when
// forced.
inline Bytes frame(std::uint8_t mid, const Bytes& payload, bool force_extended = false) {
  Bytes f{0xFA, 0xFF, mid};
  if (payload.size() > 254 || force_extended) {
    f.push_back(0xFF);
    put16(f, static_cast<std::uint16_t>(payload.size()));
  } else {
    f.push_back(static_cast<std::uint8_t>(payload.size()));
  }
  f.insert(f.end(), payload.begin(), payload.end());
  unsigned sum = 0;
  for (std::size_t i = 1; i < f.size(); ++i) sum += f[i];
  f.push_back(static_cast<std::uint8_t>((256 - sum % 256) % 256));
  return f;
}

inline Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// An MTData2 packet: id, size, data.
inline void packet(Bytes& payload, std::uint16_t id, const Bytes& data) {
  put16(payload, id);
  payload.push_back(static_cast<std::uint8_t>(data.size()));
  payload.insert(payload.end(), data.begin(), data.end());
}

using Event = std::variant<XsensData, XsensReply, ParseError>;

// Records everything the parser emits.
struct Collect {
  std::vector<Event>* events;
  void operator()(const XsensData& d) const { events->emplace_back(d); }
  void operator()(const XsensReply& r) const { events->emplace_back(r); }
  void operator()(const ParseError& e) const { events->emplace_back(e); }
};

inline std::vector<Event> parse_all(XsensParser& parser, const Bytes& bytes) {
  std::vector<Event> events;
  parser.feed(bytes, Collect{&events});
  return events;
}

template <class T>
std::vector<T> only(const std::vector<Event>& events) {
  std::vector<T> out;
  for (const auto& e : events) {
    if (const auto* t = std::get_if<T>(&e)) out.push_back(*t);
  }
  return out;
}

}  // namespace fsae::drivers::xsens::test
