#pragma once
// Reading and writing a run directory's binary files (besides the captures): the fixed-record
// logs (cycles.bin, events.bin) and the maps offered during the run, kept byte for byte
// (maps/offer-<generation>.map) so a replay offers exactly what the loop was offered, even a
// map that failed validation. Every failure names the file and what was wrong.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "msg/cycle_record.hpp"
#include "msg/map.hpp"

namespace fsae::car {

// Throws std::runtime_error naming the file when it cannot be written.
void write_offered_map(const std::filesystem::path& run_dir, const msg::Map& map,
                       std::uint32_t generation);
// Throws std::runtime_error naming the file: missing, short, or of another Map layout.
void read_offered_map(const std::filesystem::path& run_dir, std::uint32_t generation,
                      msg::Map& map);

// Whole files of fixed records. A trailing part record (power lost) is left out and counted
// in `partial_bytes`; a wrong magic, version or record size throws, both versions named.
struct CycleLog {
  std::vector<msg::CycleRecord> cycles;
  std::uint64_t partial_bytes = 0;
};
struct EventLog {
  std::vector<msg::RunEvent> events;
  std::uint64_t partial_bytes = 0;
};
CycleLog read_cycle_log(const std::filesystem::path& file);
EventLog read_event_log(const std::filesystem::path& file);

}  // namespace fsae::car
