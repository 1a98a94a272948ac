#pragma once
// The car as fsae-control sees it, published every loop cycle (a Seqlock cell in the control
// segment) for the operator's displays and logs. Health flags read false when healthy.

#include <cstdint>
#include <type_traits>

namespace fsae::msg {

// One per device fsae-control reads, in this order.
enum class Device : std::uint8_t { gps = 0, imu = 1, lidar = 2, lowlevel = 3 };
inline constexpr std::size_t kDeviceCount = 4;

// A device link as the loop judges it (the reader threads' own states are finer).
enum class DeviceHealth : std::uint8_t {
  absent = 0,     // not configured for this run
  starting = 1,   // start-up not finished
  streaming = 2,  // fresh data
  stale = 3,      // no data within the device's staleness limit: supervision brakes
  lost = 4,       // the link closed or failed; the reader is reopening it
};

struct VehicleState {
  static constexpr std::uint32_t kVersion = 2;  // 2: heading_error_rad
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t cycle;
  std::int64_t stamp_ns;  // the cycle's release (CLOCK_MONOTONIC)
  // The estimate in the loaded map's ENU frame (the run's frame without a map).
  double east_m;
  double north_m;
  double lat_deg;
  double lon_deg;
  double heading_rad;  // compass
  double speed_mps;
  double yaw_rate_radps;  // clockwise positive
  double pos_sigma_m;
  // Control.
  double cross_track_m;
  // The controller's bearing minus the heading (+ = steer right); NaN when no route is followed.
  double heading_error_rad;
  double desired_speed_mps;
  double nearest_fence_m;
  double left_edge_m;  // lidar road edge from the lidar, < 0 when none
  double right_edge_m;
  float steering;  // the command, normalised
  float throttle;
  float brake;
  std::uint8_t car_mode;        // CarMode
  std::uint8_t control_mode;    // control::ControlMode
  std::uint8_t watchdog_state;  // safety::State as last read; 255 = no fresh status
  std::uint8_t driving_allowed;
  std::uint32_t emergency_reasons;  // control's latched supervision::EmergencyReason bits
  std::uint32_t causes_now;
  std::uint32_t next_waypoint;
  std::uint32_t laps;
  std::uint32_t waypoints;       // of the loaded map, or recorded so far in record mode
  std::uint32_t map_generation;  // of the loaded map (0 = none)
  std::uint8_t estimate_stale;
  std::uint8_t device_health[kDeviceCount];  // DeviceHealth per Device
  std::uint8_t reserved2[3];
  // The loop.
  std::int64_t compute_ns;  // this cycle's step
  std::uint64_t deadline_misses;
};
static_assert(std::is_trivially_copyable_v<VehicleState>);
static_assert(sizeof(VehicleState) == 200, "shared layout: bump kVersion on change");

}  // namespace fsae::msg
