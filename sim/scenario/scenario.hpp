#pragma once
// A scenario file (config/scenarios/*.toml): datum, track, obstacles, start pose, device
// profiles and the random seed. Every error names the file, line and key.
//
//   name = "paper-loop"             seed = 1             utc_start_unix_s = 1780000000
//   [datum]    lat_deg, lon_deg, alt_m
//   [start]    east_m, north_m, heading_deg (compass: 0 north, clockwise)
//   [track]    closed, width_m, verge ("grass" | "curb" | "none"), cross_fall_pct,
//              curb_height_m, grass_roughness_m, and [[track.point]] east_m, north_m
//              (optional per point: left_m, right_m, verge, for the segment starting there)
//              [track.cones] spacing_m, outside_m, base_m, height_m: a cone line along each
//              edge (cone_lines.hpp)
//   [[obstacle]] east_m, north_m, length_m, width_m, height_m, heading_deg, class
//   [gps]      profile ("consumer" | "rtk") and any gps_profile.hpp key
//   [imu] [lidar] [lowlevel] [vehicle]: any key of those sections ([vehicle] is [sim.vehicle])
//   [vehicle.dynamics]: any key of [vehicle.dynamics] (the car's figures for this scenario)

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/devices/gps_profile.hpp"
#include "sim/devices/lidar_params.hpp"
#include "sim/devices/lowlevel_firmware.hpp"
#include "sim/devices/xsens_emulator.hpp"
#include "sim/scenario/section_table.hpp"
#include "sim/scenario/track.hpp"
#include "sim/vehicle/vehicle_params.hpp"

namespace fsae::sim {

struct Obstacle {
  double east_m = 0, north_m = 0;
  double length_m = 1, width_m = 1, height_m = 1;
  double yaw_rad = 0;      // ENU, of the length axis
  int classification = 2;  // IBEO class: 2 unknown big (protocols.md §1.6)
};

struct Scenario {
  std::string name;
  std::string file;
  std::uint64_t seed = 1;
  std::int64_t utc_start_ns = 0;
  double datum_lat_deg = 0, datum_lon_deg = 0, datum_alt_m = 0;
  double start_east_m = 0, start_north_m = 0, start_yaw_rad = 0;  // ENU yaw
  Track track;
  std::vector<Obstacle> obstacles;
  GpsProfile gps;
  XsensImuParams imu;
  LidarParams lidar;
  LowLevelFirmwareParams lowlevel;
  VehicleParams vehicle;
};

// Throws ScenarioError (file:line: key '...': what).
// vehicle_base: the [sim.vehicle] and [vehicle.dynamics] values the scenario's [vehicle] and
// [vehicle.dynamics] keys override (declared defaults when null).
Scenario load_scenario(const std::filesystem::path& path,
                       const VehicleParams* vehicle_base = nullptr);
Scenario parse_scenario(std::string_view toml_text, const std::string& source_name,
                        const VehicleParams* vehicle_base = nullptr);

// Compass heading (0 north, clockwise, degrees) <-> ENU yaw (0 east, counter-clockwise, rad).
double yaw_from_compass_deg(double heading_deg);
double compass_deg_from_yaw(double yaw_rad);

}  // namespace fsae::sim
