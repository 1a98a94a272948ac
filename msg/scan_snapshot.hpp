#pragma once
// The latest lidar scan for displays (issue 14's live view): at most kMaxPoints points of one
// scan, decimated evenly, in the loaded map's ENU frame at the car's pose when the loop
// processed it (the GPS antenna's position: the lidar's mount offset is not applied, a
// display error of under a metre). Written by fsae-control's loop at the scan rate into a
// Seqlock cell of its segment (msg/control_segment.hpp); read by fsae-operator.

#include <cstdint>
#include <type_traits>

namespace fsae::msg {

struct ScanSnapshot {
  static constexpr std::uint32_t kVersion = 1;
  static constexpr std::uint32_t kMaxPoints = 1024;
  std::uint32_t version;
  std::uint32_t count;         // points used
  std::uint64_t scans;         // scans the loop has processed (changes with each new scan)
  std::int64_t stamp_ns;       // the cycle release that processed it (CLOCK_MONOTONIC)
  std::uint32_t total_points;  // before decimation
  std::uint32_t reserved;
  double left_edge_m;  // road edges from that scan, < 0 when none (as in VehicleState)
  double right_edge_m;
  float east_m[kMaxPoints];
  float north_m[kMaxPoints];
};
static_assert(std::is_trivially_copyable_v<ScanSnapshot>);
static_assert(sizeof(ScanSnapshot) == 48 + 8 * ScanSnapshot::kMaxPoints,
              "shared layout: bump kVersion on change");

}  // namespace fsae::msg
