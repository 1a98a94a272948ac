#pragma once
// Which waypoint the car is heading for. A waypoint is reached inside the waypoint radius
// (paper §6: 2.5 m). The original counted only that, so a car that passed a waypoint just
// outside its radius turned back and orbited it (research/original-system.md §8.4 item 23).
// Here a waypoint is also passed once the car crosses the line through it square to the segment
// leading to it, provided the car is within the capture distance. Only the next waypoint is
// ever tested, and a car still short of that line (even one cutting inside a hairpin, close to
// a later waypoint) keeps it, so a waypoint the car can still reach ahead is never skipped. (A
// bisector of the turn would do for gentle turns, but in a hairpin it lies almost along the
// incoming segment and would pass a car cutting inside.)

#include <cstddef>
#include <cstdint>

#include "control/map/map_types.hpp"

namespace fsae::control::trajectory {

struct ProgressConfig {
  double waypoint_radius_m;
  // Beyond this distance crossing the bisector does not count (a car far off the route must
  // drive to the waypoint first).
  double pass_capture_m;
};

struct ProgressState {
  std::size_t next = 0;
  std::uint32_t laps = 0;
  bool finished = false;
  // Where the car was when the run started: the "previous waypoint" of the first one.
  map::EnuPoint start{};
  // The waypoint the run started heading for; on a lap map a lap is counted each time the car
  // comes back to it.
  std::size_t first = 0;
  std::uint32_t reached_in_radius = 0;
  std::uint32_t passed_outside_radius = 0;
};

void start_progress(ProgressState& s, const map::EnuPoint& car);

// The start of a run on a map: an open map is driven from its first waypoint. On a lap map the
// car may stand anywhere on the lap (after recording it, where the recording stopped, often a
// little beyond the first waypoint): the run heads for the end of the route segment nearest
// the car among those within pass_capture_m running within 45 degrees of its heading, so the
// car drives on round the lap instead of turning back for a waypoint just behind it. Off the
// route, or with no such segment, it heads for the first waypoint.
void start_progress(const map::Map& m, const ProgressConfig& c, ProgressState& s,
                    const map::EnuPoint& car, double heading_rad);

// Advances past every waypoint the car has reached or passed (at most the map's length per
// call). After the last waypoint an open map is finished; a closed one wraps to the first, and
// counts a lap on coming back to the waypoint the run started heading for.
void update_progress(const map::Map& m, const ProgressConfig& c, ProgressState& s,
                     const map::EnuPoint& car);

// The point the car is coming from: the previous waypoint, or the start position.
[[nodiscard]] map::EnuPoint previous_point(const map::Map& m, const ProgressState& s);

}  // namespace fsae::control::trajectory
