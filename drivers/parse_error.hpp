#pragma once
// What a frame-based parser (IBEO, Xsens, low-level) emits for input it rejected, besides
// counting it. NMEA has its own, richer ParseError (a reason enum and the offending field).

#include <cstdint>

namespace fsae::drivers {

struct ParseError {
  const char* reason = "";   // a static string, e.g. "bad checksum"
  std::uint64_t offset = 0;  // stream offset of the rejected frame's first byte
};

}  // namespace fsae::drivers
