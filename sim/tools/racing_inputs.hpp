#pragma once
// The adapter between the simulator's declared parameters and control/racing's plain inputs,
// on the sim side of the layering (control/ may not include sim/): the lap-time bound reads
// the very [vehicle.dynamics] figures and scenario track the simulated car drives on.

#include <filesystem>
#include <string>

#include "control/racing/car_limits.hpp"
#include "control/racing/corridor.hpp"
#include "sim/scenario/track.hpp"
#include "sim/vehicle/vehicle_params.hpp"

namespace fsae::sim::tools {

// The simulated car's figures and wheelbase, through control::trajectory::car_limits (the one
// filling of a CarLimits, so the bound and the grip rule see the same car).
[[nodiscard]] control::racing::CarLimits car_limits_from(const VehicleParams& v);

[[nodiscard]] control::racing::TrackInput track_input_from(const Track& track);

// TRACK as given to fsae-laptime: an existing path, else a scenario name in scenarios_dir
// ("paper-loop" -> scenarios_dir/paper-loop.toml). Throws std::invalid_argument naming what
// was tried and the names available.
[[nodiscard]] std::filesystem::path resolve_scenario(const std::string& track,
                                                     const std::filesystem::path& scenarios_dir);

}  // namespace fsae::sim::tools
