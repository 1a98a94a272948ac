#pragma once
// What fsae-mcap says in words about a run's records: the foxglove.Log line of each RunEvent,
// and the run's datum (the first GPS fix the loop took). Pure except find_datum, which reads
// the GPS capture.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "car/run/run_files.hpp"
#include "estimation/frames/geo_frame.hpp"
#include "msg/cycle_record.hpp"

namespace fsae::mcap {

// "gps", "imu", "scans", ... (msg::RunStream); "?" for a value none has.
[[nodiscard]] const char* stream_name(std::uint32_t stream) noexcept;

// "set_mode autonomous (laps 2, seq 5)", "the gps ring refused message 17 (...)", ...
[[nodiscard]] std::string describe_event(const msg::RunEvent& e);
// Ring drops warn; the rest inform.
[[nodiscard]] bool event_is_warning(const msg::RunEvent& e) noexcept;

struct RunDatum {
  estimation::Geodetic at;
  std::uint64_t epoch_index = 0;  // among the GPS epochs the loop's ring accepted
};

// The fix ControlCycle fixes its ENU frame on: the first epoch with a position (in range) the
// loop took, the ring's refusals (events.bin's ring_drop of the gps stream) left out. None:
// the run never had a fix. Throws as open_replay_streams for a missing or foreign capture.
[[nodiscard]] std::optional<RunDatum> find_datum(const std::filesystem::path& run_dir,
                                                 const car::EventLog& events);

}  // namespace fsae::mcap
