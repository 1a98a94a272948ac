#include "control/map/edge_sightings.hpp"

#include <cmath>

namespace fsae::control::map {

void EdgeSightings::clear() noexcept {
  for (Ring& r : rings_) r.next = r.count = 0;
}

void EdgeSightings::add(EdgeSide side, const EnuPoint& spot, double distance_m) noexcept {
  if (!(std::isfinite(distance_m) && distance_m > 0.0 && distance_m <= kMaxEdgeDistance_m) ||
      !std::isfinite(spot.east_m) || !std::isfinite(spot.north_m)) {
    return;
  }
  Ring& r = rings_[static_cast<std::size_t>(side)];
  if (r.count > 0) {
    const Sighting& last = r.items[(r.next + kCapacity - 1) % kCapacity];
    if (std::hypot(spot.east_m - last.spot.east_m, spot.north_m - last.spot.north_m) <
        kMinSpacing_m) {
      return;
    }
  }
  r.items[r.next] = {spot, distance_m};
  r.next = (r.next + 1) % kCapacity;
  if (r.count < kCapacity) ++r.count;
}

double EdgeSightings::nearest(EdgeSide side, const EnuPoint& p, double radius_m) const noexcept {
  const Ring& r = rings_[static_cast<std::size_t>(side)];
  double best_m = radius_m, distance_m = 0.0;
  for (std::size_t k = 0; k < r.count; ++k) {
    const Sighting& s = r.items[k];
    const double d = std::hypot(s.spot.east_m - p.east_m, s.spot.north_m - p.north_m);
    if (d <= best_m) best_m = d, distance_m = s.distance_m;
  }
  return distance_m;
}

}  // namespace fsae::control::map
