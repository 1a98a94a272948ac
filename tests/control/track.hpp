#pragma once
// A test track for closed-loop runs of control/ alone: a rounded rectangle, 60 m x 50 m with
// 10 m corner radii, sampled every 0.1 m. The dense line is the truth a car is measured
// against; record_route() "records" a map from it the way the recorder does (every 5.5 m).

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "control/map/map_types.hpp"

namespace fsae::control::test {

inline std::vector<map::EnuPoint> rounded_rectangle() {
  using map::EnuPoint;
  std::vector<EnuPoint> pts;
  const double r = 10.0;
  auto straight = [&](EnuPoint a, EnuPoint b) {
    const double len = std::hypot(b.east_m - a.east_m, b.north_m - a.north_m);
    for (double d = 0.0; d < len; d += 0.1) {
      pts.push_back({a.east_m + (b.east_m - a.east_m) * d / len,
                     a.north_m + (b.north_m - a.north_m) * d / len});
    }
  };
  auto arc = [&](EnuPoint centre, double from_rad) {
    for (double a = 0.0; a < std::numbers::pi / 2; a += 0.1 / r) {
      const double t = from_rad - a;  // clockwise in the (east, north) plane
      pts.push_back({centre.east_m + r * std::cos(t), centre.north_m + r * std::sin(t)});
    }
  };
  constexpr double kPi = std::numbers::pi;
  straight({0, 10}, {0, 40});  // the last arc ends at (0, 10): a closed loop
  arc({10, 40}, kPi);
  straight({10, 50}, {50, 50});
  arc({50, 40}, kPi / 2);
  straight({60, 40}, {60, 10});
  arc({50, 10}, 0.0);
  straight({50, 0}, {10, 0});
  arc({10, 10}, -kPi / 2);
  return pts;
}

inline std::unique_ptr<map::Map> record_route(const std::vector<map::EnuPoint>& line,
                                              double spacing_m = 5.5) {
  auto m = std::make_unique<map::Map>();
  m->has_datum = true;
  double driven = 0.0;
  for (std::size_t i = 0; i < line.size() && m->waypoint_count < map::kMaxWaypoints; ++i) {
    if (i > 0) {
      driven +=
          std::hypot(line[i].east_m - line[i - 1].east_m, line[i].north_m - line[i - 1].north_m);
    }
    if (i == 0 || driven >= spacing_m) {
      m->waypoints[m->waypoint_count++] = {line[i], 0.0};
      driven = 0.0;
    }
  }
  return m;
}

inline double distance_to_line(const std::vector<map::EnuPoint>& line, map::EnuPoint p) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const map::EnuPoint a = line[i];
    const map::EnuPoint b = line[i + 1];
    const double se = b.east_m - a.east_m;
    const double sn = b.north_m - a.north_m;
    const double l2 = se * se + sn * sn;
    double t = l2 > 0 ? ((p.east_m - a.east_m) * se + (p.north_m - a.north_m) * sn) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(p.east_m - a.east_m - t * se, p.north_m - a.north_m - t * sn));
  }
  return best;
}

}  // namespace fsae::control::test
