#include "car/app/scan_publish.hpp"

#include <cmath>

namespace fsae::car {

void fill_scan_snapshot(std::span<const estimation::LidarScanPoint> points,
                        const msg::VehicleState& state, LidarOffset lidar, std::uint64_t scans,
                        msg::ScanSnapshot& out) noexcept {
  out.version = msg::ScanSnapshot::kVersion;
  out.scans = scans;
  out.stamp_ns = state.stamp_ns;
  out.total_points = static_cast<std::uint32_t>(points.size());
  out.left_edge_m = state.left_edge_m;
  out.right_edge_m = state.right_edge_m;
  // Every k-th point, k the least that fits: an even thinning across the scan's angles.
  const std::size_t k =
      (points.size() + msg::ScanSnapshot::kMaxPoints - 1) / msg::ScanSnapshot::kMaxPoints;
  const double s = std::sin(state.heading_rad), c = std::cos(state.heading_rad);
  std::uint32_t n = 0;
  for (std::size_t i = 0; k > 0 && i < points.size() && n < msg::ScanSnapshot::kMaxPoints; i += k) {
    const double x = lidar.forward_m + points[i].x_m, y = lidar.left_m + points[i].y_m;
    // Compass heading: forward is (sin h, cos h) in (east, north), left is (-cos h, sin h).
    out.east_m[n] = static_cast<float>(state.east_m + x * s - y * c);
    out.north_m[n] = static_cast<float>(state.north_m + x * c + y * s);
    ++n;
  }
  out.count = n;
}

}  // namespace fsae::car
