#pragma once
// Helpers for the NMEA tests. The checksum is computed here independently of the parser.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "drivers/nmea/nmea_parser.hpp"

namespace fsae::drivers::nmea::test {

// XOR of the characters between '$' and '*', written again here rather than using the parser's.
inline unsigned test_xor(std::string_view body) {
  unsigned x = 0;
  for (const char c : body) x ^= static_cast<unsigned char>(c);
  return x;
}

// "$<body>*HH\r\n" with an upper-case checksum.
inline std::string sentence(std::string_view body) {
  char hex[4];
  std::snprintf(hex, sizeof hex, "%02X", test_xor(body));
  // append() rather than operator+: g++ 12 -O3 raises a false -Wrestrict on the latter.
  std::string out;
  out.reserve(body.size() + 6);
  out.append("$").append(body).append("*").append(hex).append("\r\n");
  return out;
}

using Item = std::variant<ParseError, Gga, Rmc, Vtg, Gsa, Gsv, Gst, PmtkAck>;

inline std::span<const std::uint8_t> bytes_of(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

inline std::vector<Item> parse_all(Parser& parser, std::string_view text) {
  std::vector<Item> out;
  parser.feed(bytes_of(text), [&](const auto& m) { out.emplace_back(m); });
  return out;
}

inline std::vector<Item> parse_all(std::string_view text) {
  Parser parser;
  return parse_all(parser, text);
}

// The single message `text` decodes to, as T (fails the test if it is anything else).
template <class T>
T only(std::string_view text) {
  const auto items = parse_all(text);
  if (items.size() != 1 || !std::holds_alternative<T>(items[0])) {
    ADD_FAILURE() << "expected exactly one message of the asked type from: " << text << " (got "
                  << items.size() << " items"
                  << (items.size() == 1 && std::holds_alternative<ParseError>(items[0])
                          ? std::string(", error ") +
                                to_string(std::get<ParseError>(items[0]).reason) + " field " +
                                std::to_string(std::get<ParseError>(items[0]).field)
                          : std::string())
                  << ")";
    return T{};
  }
  return std::get<T>(items[0]);
}

inline ErrorReason error_of(std::string_view text) {
  const auto items = parse_all(text);
  if (items.size() != 1 || !std::holds_alternative<ParseError>(items[0])) {
    ADD_FAILURE() << "expected one error from: " << text;
    return ErrorReason::malformed;
  }
  return std::get<ParseError>(items[0]).reason;
}

}  // namespace fsae::drivers::nmea::test
