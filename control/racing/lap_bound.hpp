#pragma once
// The minimum-lap-time bound of a track for a car: the minimum-curvature line inside the
// corridor (corridor.hpp, min_curvature.hpp), refused where it still turns tighter than the
// car's turning circle, and the quasi-steady-state speed profile on it (qss_profile.hpp).
// With line_search, the lines of the curvature-length family (kLengthWeights) are profiled
// too and the fastest drivable one is the bound's. Pure; allocates (off the loop).

#include <array>
#include <stdexcept>
#include <string>

#include "control/racing/car_limits.hpp"
#include "control/racing/corridor.hpp"
#include "control/racing/min_curvature.hpp"
#include "control/racing/qss_profile.hpp"
#include "control/racing/racing_params.hpp"

namespace fsae::control::racing {

// A line the car cannot drive: where and why.
struct TooTightError : std::invalid_argument {
  TooTightError(const std::string& what, double station, double radius)
      : std::invalid_argument(what), station_m(station), radius_m(radius) {}
  double station_m;  // along the given centre line
  double radius_m;   // of the line there
};

// Length weights (1/m^3) tried by line_search: 0 and roughly 1 / R^2 for R from 100 m to 3 m.
inline constexpr std::array<double, 8> kLengthWeights{0, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1};

struct LapBound {
  Corridor corridor;
  RacingLine line;
  SpeedProfile profile;
  double length_weight_pm3 = 0;         // of the line chosen (0: minimum curvature)
  double min_curvature_lap_s = 0;       // the profile on the minimum-curvature line
  double centre_lap_s = 0;              // the profile on the centre line, for comparison
  double centre_squared_curvature = 0;  // integral of kappa^2 ds, 1/m
  double line_squared_curvature = 0;
  double min_radius_m = 0;  // tightest point of the line
  double turning_radius_m = 0;
};

// Throws std::invalid_argument (from the parts, naming the problem) for a bad track or car,
// TooTightError where the line turns tighter than the car can (the station and both radii).
// An open track starts at rest and finishes flying.
[[nodiscard]] LapBound compute_lap_bound(const TrackInput& track, const CarLimits& car,
                                         const RacingConfig& config);

}  // namespace fsae::control::racing
