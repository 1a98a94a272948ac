#include "car/cycle/lap_closing.hpp"

#include <cmath>

namespace fsae::car {

void close_recorded_lap(msg::Map& m, double spacing_m) noexcept {
  const auto from_start_m = [&m](std::size_t k) {
    const msg::EnuPoint a = m.waypoints[0].pos, b = m.waypoints[k].pos;
    return std::hypot(a.east_m - b.east_m, a.north_m - b.north_m);
  };
  // Six or more: a shorter recording is no lap to cut (its second half is its start).
  for (std::size_t k = m.waypoint_count / 2; m.waypoint_count >= 6 && k < m.waypoint_count; ++k) {
    if (from_start_m(k) <= 0.5 * spacing_m) {
      m.waypoint_count = k;
      break;
    }
  }
  if (m.waypoint_count >= 3) m.closed = from_start_m(m.waypoint_count - 1) <= 2.0 * spacing_m;
}

}  // namespace fsae::car
