#pragma once
// What a transport counts, readable by the rest of the system (published through a Seqlock by
// the reader thread that owns the link).

#include <cstdint>

namespace fsae::drivers {

enum class LinkState : std::uint8_t { closed, open, backoff };

struct LinkCounters {
  std::uint64_t bytes_rx = 0;
  std::uint64_t bytes_tx = 0;
  std::uint64_t timeouts = 0;  // reads that saw no byte within their timeout
  std::uint64_t opens = 0;     // successful opens or connects
  std::uint64_t open_failures = 0;
  std::uint64_t reconnects = 0;   // successful opens after the first
  std::uint64_t disconnects = 0;  // links lost while open (device vanished, peer closed, error)
  std::uint64_t write_failures = 0;
  std::uint64_t ring_drops = 0;  // messages the reader could not push (set by the reader)
};

// Result of one blocking read.
enum class ReadStatus : std::uint8_t { data, timeout, closed };

struct ReadResult {
  ReadStatus status = ReadStatus::timeout;
  std::size_t bytes = 0;
  std::int64_t rx_time_ns = 0;  // CLOCK_MONOTONIC right after the read returned
  int error = 0;                // errno when status is closed because of an error, else 0
};

}  // namespace fsae::drivers
