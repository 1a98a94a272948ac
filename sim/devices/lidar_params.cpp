#include "sim/devices/lidar_params.hpp"

namespace fsae::sim {

const config::Section<LidarParams>& lidar_section() {
  using P = LidarParams;
  using config::integer;
  using config::real;
  // Mounting: the UWA car's lidar height (1.225 m) and 4 deg downward mount
  // (protocols.md §1.5, §1.9), which puts the four layers on the road 13-25 m ahead.
  static const config::Section<P> section{
      "lidar",
      {
          integer("port", &P::port, "", 1, 65535, 12002, "TCP port of the emulated Lux"),
          integer("device_id", &P::device_id, "", 0, 255, 1, "Device ID in message headers"),
          real("scan_hz", &P::scan_hz, "Hz", 12.5, 50, 12.5, "Scan frequency at power-up"),
          real("resolution_deg", &P::resolution_deg, "deg", 0.125, 1.0, 0.25,
               "Horizontal step of each layer (constant resolution)"),
          real("start_angle_deg", &P::start_angle_deg, "deg", -59, 50, 50,
               "First angle of a scan, + left (limit +50)"),
          real("end_angle_deg", &P::end_angle_deg, "deg", -60, 49, -60,
               "Last angle of a scan (limit -60)"),
          real("mount_x_m", &P::mount_x_m, "m", -5, 5, 1.4, "Lidar ahead of the centre of mass"),
          real("mount_y_m", &P::mount_y_m, "m", -2, 2, 0, "Lidar left of the centre of mass"),
          real("mount_z_m", &P::mount_z_m, "m", 0.1, 3, 1.225, "Lidar above the ground"),
          real("mount_pitch_deg", &P::mount_pitch_deg, "deg", -20, 20, 4.0,
               "Downward tilt of the scan planes"),
          real("mount_yaw_deg", &P::mount_yaw_deg, "deg", -180, 180, 0, "Yaw of the lidar, + left"),
          real("range_min_m", &P::range_min_m, "m", 0.1, 10, 0.3, "Shortest range reported"),
          real("range_max_m", &P::range_max_m, "m", 10, 300, 200, "Longest range reported"),
          real("range_noise_m", &P::range_noise_m, "m", 0, 1, 0.04, "Range noise sigma"),
      }};
  return section;
}

}  // namespace fsae::sim
