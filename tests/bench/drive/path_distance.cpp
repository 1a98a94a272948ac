#include "tests/bench/drive/path_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsae::bench {

double distance_to_polyline(std::span<const control::map::EnuPoint> path, bool closed,
                            const control::map::EnuPoint& p) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = path.size();
  if (n == 1) return std::hypot(p.east_m - path[0].east_m, p.north_m - path[0].north_m);
  for (std::size_t i = 0; i + 1 < n || (closed && i < n); ++i) {
    const control::map::EnuPoint a = path[i], b = path[(i + 1) % n];
    const double dx = b.east_m - a.east_m, dy = b.north_m - a.north_m;
    const double len2 = dx * dx + dy * dy;
    double u = len2 > 0 ? ((p.east_m - a.east_m) * dx + (p.north_m - a.north_m) * dy) / len2 : 0;
    u = std::clamp(u, 0.0, 1.0);
    best = std::min(best, std::hypot(p.east_m - a.east_m - u * dx, p.north_m - a.north_m - u * dy));
  }
  return best;
}

}  // namespace fsae::bench
