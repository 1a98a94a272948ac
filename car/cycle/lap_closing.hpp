#pragma once
// A finished recording as a map: a lap ends where it began. Within two waypoint spacings of
// the start is a closed map; a recording that ran on past the start would lay its last
// waypoints over the first ones, and the closing chord would run backwards (a hairpin at the
// seam that the car cannot drive and the editor flags), so the lap is cut at its return: the
// first waypoint of the second half within half a spacing of the start, which stands for the
// start itself. Pure and allocation-free (the loop calls it when a recording ends).

#include "msg/map.hpp"

namespace fsae::car {

void close_recorded_lap(msg::Map& m, double spacing_m) noexcept;

}  // namespace fsae::car
