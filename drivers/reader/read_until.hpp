#pragma once
// The wait in every start-up exchange with a device (MTK rate, Xsens configuration, IBEO
// commands): read and parse until the caller has seen what it was waiting for, or a deadline.
// Messages that arrive meanwhile (the device keeps streaming) are parsed and passed on, so the
// parser's counters stay true. Blocking: reader threads only.

#include <cstdint>
#include <span>

#include "drivers/transport/stream_link.hpp"
#include "rt/clock.hpp"

namespace fsae::drivers {

// `wanted(message)` returns true for the message that ends the wait. Returns true if one came
// before `deadline_ns` (CLOCK_MONOTONIC).
template <class Parser, class Wanted>
bool read_until_blocking(StreamLink& link, Parser& parser, std::span<std::uint8_t> buf,
                         std::int64_t deadline_ns, Wanted&& wanted) {
  bool seen = false;
  for (std::int64_t now = rt::monotonic_now_ns(); !seen && now < deadline_ns;
       now = rt::monotonic_now_ns()) {
    // Rounded up, so a wait never ends a little before the deadline with nothing read.
    const int left_ms = static_cast<int>((deadline_ns - now + 999'999) / 1'000'000);
    const ReadResult r = link.read_blocking(buf, left_ms);
    if (r.status != ReadStatus::data) continue;
    parser.feed(buf.first(r.bytes), [&](const auto& message) {
      if (!seen && wanted(message)) seen = true;
    });
  }
  return seen;
}

}  // namespace fsae::drivers
