#include "config/vehicle_geometry.hpp"

#include <stdexcept>
#include <string>

namespace fsae::config {

const Section<VehicleGeometry>& vehicle_geometry_section() {
  using G = VehicleGeometry;
  // The defaults are the simulated car's (sim/vehicle: wheelbase 1.6 m, centre of mass 0.86 m
  // behind the front axle, its GPS antenna at the centre of mass, the IBEO 1.4 m ahead of it at
  // 1.225 m), which are typical small-FSAE figures, not measurements of REV: measure the car.
  static const Section<G> section{
      "vehicle",
      {real("wheelbase_m", &G::wheelbase_m, "m", 1.0, 3.0, 1.6, "Front to rear axle"),
       real("cg_to_front_m", &G::cg_to_front_m, "m", 0.1, 2.9, 0.86,
            "Centre of mass to the front axle (rear-biased car)"),
       real("antenna_x_m", &G::antenna_x_m, "m", -3, 3, 0,
            "GNSS antenna ahead of the centre of mass (the estimate's reference point)"),
       real("antenna_y_m", &G::antenna_y_m, "m", -2, 2, 0, "GNSS antenna left of the centre line"),
       real("lidar_x_m", &G::lidar_x_m, "m", -5, 5, 1.4, "Lidar ahead of the centre of mass"),
       real("lidar_y_m", &G::lidar_y_m, "m", -2, 2, 0, "Lidar left of the centre line"),
       real("lidar_z_m", &G::lidar_z_m, "m", 0.1, 3, 1.225, "Lidar above the ground"),
       real("imu_x_m", &G::imu_x_m, "m", -3, 3, 0, "IMU ahead of the centre of mass"),
       real("imu_y_m", &G::imu_y_m, "m", -2, 2, 0, "IMU left of the centre line"),
       real("imu_z_m", &G::imu_z_m, "m", 0, 3, 0.3, "IMU above the ground")}};
  return section;
}

const VehicleGeometry& default_vehicle_geometry() {
  static const VehicleGeometry g = vehicle_geometry_section().defaults();
  return g;
}

void check_vehicle_geometry(const VehicleGeometry& g) {
  if (g.cg_to_front_m >= g.wheelbase_m) {
    throw std::invalid_argument(
        "vehicle.cg_to_front_m = " + std::to_string(g.cg_to_front_m) +
        " m must be less than vehicle.wheelbase_m = " + std::to_string(g.wheelbase_m) + " m");
  }
  const double from_rear_m = g.antenna_from_rear_axle_m();
  if (from_rear_m <= 0 || from_rear_m >= g.wheelbase_m) {
    throw std::invalid_argument("vehicle.antenna_x_m = " + std::to_string(g.antenna_x_m) +
                                " m puts the antenna outside the axles (" +
                                std::to_string(from_rear_m) + " m ahead of the rear axle)");
  }
}

}  // namespace fsae::config
