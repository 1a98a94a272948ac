#pragma once
// A map of the scenario's surveyed centre line, made by control's own MapRecorder as if the
// car had driven it exactly (a waypoint every recording.spacing_m from the scenario's start):
// the stand-in the mission drives when no lap can be recorded (fsae-sim without its simulated
// driver), so autonomy, STOP and the kills still run at speed. Its laps are measured against
// the centre line and are not comparable with the in-process benchmark, which drives a
// recorded lap.

#include <filesystem>
#include <vector>

#include "control/map/map_types.hpp"
#include "sim/scenario/scenario.hpp"

namespace fsae::mission {

struct CentreLine {
  std::vector<control::map::EnuPoint> path;  // scenario ENU, every 0.2 m from the start
  std::filesystem::path map_file;            // .wyp, written atomically
};

// Throws std::runtime_error with the recorder's or the writer's message.
[[nodiscard]] CentreLine write_centre_line_map(const sim::Scenario& scenario,
                                               const std::filesystem::path& map_file);

}  // namespace fsae::mission
