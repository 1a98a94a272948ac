#include "control/trajectory/progress.hpp"

#include <algorithm>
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

// A car started on a lap stands roughly along it; 45 degrees tells the segment it is on from
// the one coming back the other way in a hairpin (180 degrees) or crossing it (90).
constexpr double kStartAlignCos = 0.7071;

void start_progress(const map::Map& m, const ProgressConfig& c, ProgressState& s,
                    const map::EnuPoint& car, double heading_rad) {
  start_progress(s, car);
  const std::size_t n = m.waypoint_count;
  if (!m.closed || n < 2) return;
  const map::EnuPoint forward{std::sin(heading_rad), std::cos(heading_rad)};
  double best_m = c.pass_capture_m;
  for (std::size_t i = 0; i < n; ++i) {
    const map::EnuPoint a = m.waypoints[i].pos, b = m.waypoints[(i + 1) % n].pos;
    const double de = b.east_m - a.east_m, dn = b.north_m - a.north_m;
    const double len2 = de * de + dn * dn;
    if (len2 <= 0.0 ||
        de * forward.east_m + dn * forward.north_m <= kStartAlignCos * std::sqrt(len2)) {
      continue;
    }
    double u = ((car.east_m - a.east_m) * de + (car.north_m - a.north_m) * dn) / len2;
    u = std::clamp(u, 0.0, 1.0);
    const double d = distance_m(car, {a.east_m + u * de, a.north_m + u * dn});
    if (d < best_m) best_m = d, s.next = (i + 1) % n;
  }
  s.first = s.next;
}

map::EnuPoint previous_point(const map::Map& m, const ProgressState& s) {
  if (s.next > 0) return m.waypoints[s.next - 1].pos;
  // Heading for the first waypoint on a lap, having come round from the last one (a later lap,
  // or a run that started elsewhere on the lap).
  if (m.closed && (s.laps > 0 || s.first != 0) && m.waypoint_count > 0) {
    return m.waypoints[m.waypoint_count - 1].pos;
  }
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
    } else {
      s.finished = true;
      return;
    }
    if (s.next == s.first) ++s.laps;
  }
}

}  // namespace fsae::control::trajectory
