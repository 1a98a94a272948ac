#include "car/adapt/sightings.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::car::adapt {

SightingPose pose_at_sighting(const estimation::NavEstimate& e, const MapFrames& frames,
                              const drivers::ibeo::IbeoObjectList& list,
                              std::int64_t utc_at_zero_ns) {
  std::int64_t seen_ns = list.scan_start_time_unix_ns - utc_at_zero_ns;
  if (list.object_count > 0) seen_ns += std::int64_t{list.objects[0].relative_time_ms} * 1'000'000;
  const double back_s = static_cast<double>(e.time_ns - seen_ns) * 1e-9;
  return {frames.to_map(e.east_m - e.v_east_mps * back_s, e.north_m - e.v_north_mps * back_s),
          e.heading_rad - e.yaw_rate_radps * back_s};
}

std::size_t place_objects(const drivers::ibeo::IbeoObjectList& list, const SightingPose& pose,
                          double lidar_forward_m, double lidar_left_m, double max_range_m,
                          std::span<control::map::EnuPoint> out) noexcept {
  const double fe = std::sin(pose.heading_rad), fn = std::cos(pose.heading_rad);  // forward
  std::size_t n = 0;
  const std::size_t count = std::min<std::size_t>(list.object_count, list.objects.size());
  for (std::size_t i = 0; i < count && n < out.size(); ++i) {
    const drivers::ibeo::IbeoObject& o = list.objects[i];
    if (std::hypot(o.reference_x_m, o.reference_y_m) > max_range_m) continue;
    const double x = lidar_forward_m + o.reference_x_m, y = lidar_left_m + o.reference_y_m;
    out[n++] = {pose.at.east_m + x * fe - y * fn, pose.at.north_m + x * fn + y * fe};
  }
  return n;
}

}  // namespace fsae::car::adapt
