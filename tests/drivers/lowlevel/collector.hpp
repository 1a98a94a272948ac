#pragma once
// Test sink: records everything a lowlevel::Parser emits, in order.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "drivers/lowlevel/lowlevel_parser.hpp"

namespace fsae::drivers::lowlevel::test {

using Event = std::variant<Ack, ErrorReport, Booted, Status, UnknownLine, ParseError>;

struct Collector {
  std::vector<Event> events;
  template <class M>
  void operator()(const M& m) {
    events.emplace_back(m);
  }
  template <class M>
  [[nodiscard]] std::vector<M> all() const {
    std::vector<M> out;
    for (const auto& e : events) {
      if (const M* m = std::get_if<M>(&e)) out.push_back(*m);
    }
    return out;
  }
};

inline std::span<const std::uint8_t> bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

inline Collector parse(std::string_view s, Parser& parser) {
  Collector c;
  parser.feed(bytes(s), c);
  return c;
}

}  // namespace fsae::drivers::lowlevel::test
