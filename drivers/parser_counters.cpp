#include "drivers/parser_counters.hpp"

namespace fsae::drivers {

std::string to_string(const ParserCounters& c) {
  return "bytes=" + std::to_string(c.bytes) + " frames=" + std::to_string(c.frames) +
         " checksum_errors=" + std::to_string(c.checksum_errors) +
         " resyncs=" + std::to_string(c.resyncs) +
         " discarded_bytes=" + std::to_string(c.discarded_bytes) +
         " malformed=" + std::to_string(c.malformed) + " oversized=" + std::to_string(c.oversized) +
         " unknown=" + std::to_string(c.unknown);
}

}  // namespace fsae::drivers
