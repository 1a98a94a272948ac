#pragma once
// Counters every wire-protocol parser keeps (style.md §8: count every bad checksum, resync and
// drop, and publish the counters). Plain integers: a parser has one owner thread; readers
// publish a copy through a Seqlock.

#include <cstdint>
#include <string>

namespace fsae::drivers {

struct ParserCounters {
  std::uint64_t bytes = 0;            // bytes fed
  std::uint64_t frames = 0;           // well-formed messages emitted
  std::uint64_t checksum_errors = 0;  // frames whose checksum did not match
  std::uint64_t resyncs = 0;          // times the parser discarded bytes to find a frame start
  std::uint64_t discarded_bytes = 0;  // bytes thrown away while resynchronising
  std::uint64_t malformed = 0;        // frames with a good checksum whose content was invalid
  std::uint64_t oversized = 0;        // frames longer than the protocol (or buffer) allows
  std::uint64_t unknown = 0;          // well-formed frames of a type this parser does not decode

  [[nodiscard]] std::uint64_t errors() const noexcept {
    return checksum_errors + malformed + oversized;
  }
};

// "bytes=... frames=... checksum_errors=..." for logs and the decoder's last line.
[[nodiscard]] std::string to_string(const ParserCounters& counters);

}  // namespace fsae::drivers
