#pragma once
// [lidar] of a scenario: the emulated IBEO Lux's mounting, scan pattern, noise and server.

#include "config/params.hpp"

namespace fsae::sim {

struct LidarParams {
  int port;                // TCP server port
  int device_id;           // header device ID
  double scan_hz;          // power-up scan frequency (12.5, 25 or 50; 0x1102 changes it)
  double resolution_deg;   // horizontal step within one layer
  double start_angle_deg;  // first (left) angle, + left
  double end_angle_deg;    // last (right) angle
  double mount_x_m;        // ahead of the centre of mass
  double mount_y_m;        // left of it
  double mount_z_m;        // above the ground
  double mount_pitch_deg;  // + nose down
  double mount_yaw_deg;
  double range_min_m;
  double range_max_m;
  double range_noise_m;  // white noise on each distance
};

const config::Section<LidarParams>& lidar_section();

}  // namespace fsae::sim
