#pragma once
// [vehicle]: where things are on the car, declared once. The estimation (wheelbase, the GNSS
// antenna's lever from the rear axle), control (Stanley's front axle ahead of the estimate's
// reference point, its wheelbase), the lidar's mount (objects, landmarks) and the simulator's
// car all derive their geometry from this one table (car/cycle, sim/scenario), so one edit
// moves the antenna for everyone.
//
// Body frame: origin at the centre of mass (the vehicle model's reference, so the simulator's
// figures come out of it unchanged), x forward, y left; heights are above the ground. The
// estimate's reference point is the GNSS antenna (the ESKF tracks the antenna).

#include "config/params.hpp"

namespace fsae::config {

struct VehicleGeometry {
  double wheelbase_m;
  double cg_to_front_m;  // centre of mass to the front axle (the rest is to the rear)
  double antenna_x_m;
  double antenna_y_m;
  double lidar_x_m;
  double lidar_y_m;
  double lidar_z_m;
  double imu_x_m;
  double imu_y_m;
  double imu_z_m;

  // The antenna ahead of the rear axle (the ESKF's lateral-velocity lever).
  [[nodiscard]] double antenna_from_rear_axle_m() const noexcept {
    return wheelbase_m - cg_to_front_m + antenna_x_m;
  }
  // The front axle ahead of the antenna (Stanley's error is measured there).
  [[nodiscard]] double front_axle_from_antenna_m() const noexcept {
    return cg_to_front_m - antenna_x_m;
  }
  // The lidar ahead of and left of the antenna (sightings are placed from the estimate).
  [[nodiscard]] double lidar_from_antenna_x_m() const noexcept { return lidar_x_m - antenna_x_m; }
  [[nodiscard]] double lidar_from_antenna_y_m() const noexcept { return lidar_y_m - antenna_y_m; }
};

const Section<VehicleGeometry>& vehicle_geometry_section();

// The declared defaults, computed once: what a part's own geometry fields start from (each
// part keeps plain fields for speed; the composition, car/cycle, sets them from the configured
// [vehicle]).
[[nodiscard]] const VehicleGeometry& default_vehicle_geometry();

// Throws std::invalid_argument naming the keys when the points do not fit the car (a centre
// of mass or an antenna outside the wheelbase).
void check_vehicle_geometry(const VehicleGeometry& g);

}  // namespace fsae::config
