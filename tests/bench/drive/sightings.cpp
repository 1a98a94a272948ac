#include "tests/bench/drive/sightings.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::bench {

void place_objects(const drivers::ibeo::IbeoObjectList& list, const cm::EnuPoint& at,
                   double heading_rad, double mount_forward_m, double max_range_m,
                   std::vector<cm::EnuPoint>& out) {
  out.clear();
  const double fe = std::sin(heading_rad), fn = std::cos(heading_rad);  // forward
  for (std::size_t i = 0; i < std::min<std::size_t>(list.object_count, list.objects.size()); ++i) {
    const drivers::ibeo::IbeoObject& o = list.objects[i];
    const double x = mount_forward_m + o.reference_x_m, y = o.reference_y_m;  // y: left
    if (std::hypot(o.reference_x_m, o.reference_y_m) > max_range_m) continue;
    out.push_back({at.east_m + x * fe - y * fn, at.north_m + x * fn + y * fe});
  }
}

SightingPose pose_at_sighting(const estimation::NavEstimate& e, const Frames& frames,
                              const drivers::ibeo::IbeoObjectList& list,
                              std::int64_t utc_at_zero_ns) {
  std::int64_t seen_ns = list.scan_start_time_unix_ns - utc_at_zero_ns;
  if (list.object_count > 0) seen_ns += std::int64_t{list.objects[0].relative_time_ms} * 1'000'000;
  const double back_s = static_cast<double>(e.time_ns - seen_ns) * 1e-9;
  return {frames.to_map(e.east_m - e.v_east_mps * back_s, e.north_m - e.v_north_mps * back_s),
          e.heading_rad - e.yaw_rate_radps * back_s};
}

}  // namespace fsae::bench
