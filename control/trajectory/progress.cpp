#include "control/trajectory/progress.hpp"

#include <cmath>

#include "control/controllers/angle.hpp"

namespace fsae::control::trajectory {

namespace {

map::EnuPoint unit(double e, double n) {
  const double len = std::hypot(e, n);
  if (len < 1e-9) return {0.0, 0.0};
  return {e / len, n / len};
}

bool passed(const map::Map& m, const ProgressConfig& c, const ProgressState& s,
            const map::EnuPoint& car) {
  const map::EnuPoint wp = m.waypoints[s.next].pos;
  const double d = distance_m(car, wp);
  if (d <= c.waypoint_radius_m) return true;
  if (d > c.pass_capture_m) return false;
  const map::EnuPoint from = previous_point(m, s);
  const map::EnuPoint dir_in = unit(wp.east_m - from.east_m, wp.north_m - from.north_m);
  if (dir_in.east_m == 0.0 && dir_in.north_m == 0.0) return false;
  return (car.east_m - wp.east_m) * dir_in.east_m + (car.north_m - wp.north_m) * dir_in.north_m >
         0.0;
}

}  // namespace

void start_progress(ProgressState& s, const map::EnuPoint& car) {
  s = ProgressState{};
  s.start = car;
}

map::EnuPoint previous_point(const map::Map& m, const ProgressState& s) {
  if (s.next > 0) return m.waypoints[s.next - 1].pos;
  if (m.closed && s.laps > 0 && m.waypoint_count > 0) return m.waypoints[m.waypoint_count - 1].pos;
  return s.start;
}

void update_progress(const map::Map& m, const ProgressConfig& c, ProgressState& s,
                     const map::EnuPoint& car) {
  // A map swapped for a shorter one under a running car ends the run rather than follow
  // waypoints that are no longer there.
  if (s.finished || s.next >= m.waypoint_count) {
    s.finished = true;
    return;
  }
  for (std::size_t guard = 0; guard < m.waypoint_count && passed(m, c, s, car); ++guard) {
    if (distance_m(car, m.waypoints[s.next].pos) <= c.waypoint_radius_m) {
      ++s.reached_in_radius;
    } else {
      ++s.passed_outside_radius;
    }
    if (s.next + 1 < m.waypoint_count) {
      ++s.next;
    } else if (m.closed) {
      s.next = 0;
      ++s.laps;
    } else {
      s.finished = true;
      return;
    }
  }
}

}  // namespace fsae::control::trajectory
