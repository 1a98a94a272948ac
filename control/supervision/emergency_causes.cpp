#include "control/supervision/emergency_causes.hpp"

#include <cmath>
#include <limits>

namespace fsae::control::supervision {

FenceCheck check_fences(const map::Map& m, const SupervisionConfig& c, const map::EnuPoint& car) {
  FenceCheck out;
  // Squared distances: 1024 posts at every step is about a microsecond with no sqrt in the loop.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m.fence_count; ++i) {
    const double de = m.fence_posts[i].east_m - car.east_m;
    const double dn = m.fence_posts[i].north_m - car.north_m;
    const double d2 = de * de + dn * dn;
    if (d2 < best) {
      best = d2;
      out.nearest_index = static_cast<std::uint32_t>(i);
    }
  }
  out.nearest_m = std::sqrt(best);
  out.too_close = out.nearest_m <= c.fence_distance_m;
  return out;
}

std::uint32_t emergency_causes(const SupervisionConfig& c, const FenceCheck& fence,
                               bool estimate_stale, double estimate_age_s,
                               const SensorHealth& sensors) {
  std::uint32_t causes = emergency_none;
  if (fence.too_close) causes |= emergency_fence_post;
  // Written so that a NaN age counts as stale.
  if (estimate_stale || !(estimate_age_s <= c.max_estimate_age_s)) {
    causes |= emergency_estimate_stale;
  }
  if (sensors.gps_stale || sensors.imu_stale || sensors.lowlevel_stale) {
    causes |= emergency_sensor_stale;
  }
  return causes;
}

}  // namespace fsae::control::supervision
