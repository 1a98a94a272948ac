#pragma once
// The live view's scan (msg::ScanSnapshot): the cycle's last processed scan, decimated evenly
// to at most kMaxPoints and placed in the map's ENU frame at the car's pose. RT-safe: no
// allocation, no system call; the loop stores the result into the control segment's cell.

#include <cstdint>
#include <span>

#include "estimation/road_edges/road_edges.hpp"
#include "msg/scan_snapshot.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::car {

// Where the lidar sits from the point the estimate's pose is of (the GPS antenna):
// config::VehicleGeometry's lidar_from_antenna_x_m / _y_m.
struct LidarOffset {
  double forward_m = 0.0;
  double left_m = 0.0;
};

// `points` in the lidar frame (x forward, y left); the pose, stamp and edges from `state`.
void fill_scan_snapshot(std::span<const estimation::LidarScanPoint> points,
                        const msg::VehicleState& state, LidarOffset lidar, std::uint64_t scans,
                        msg::ScanSnapshot& out) noexcept;

}  // namespace fsae::car
