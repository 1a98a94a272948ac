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
      {real("wheelbase_m", &G::wheelbase_m, "m", 0.5, 5, 1.6, "Front to rear axle"),
       real("cg_x_m", &G::cg_x_m, "m", 0, 5, 0.74, "Centre of mass ahead of the rear axle"),
       real("antenna_x_m", &G::antenna_x_m, "m", -2, 5, 0.74,
            "GNSS antenna ahead of the rear axle (the estimate's reference point)"),
       real("antenna_y_m", &G::antenna_y_m, "m", -2, 2, 0, "GNSS antenna left of the centre line"),
       real("lidar_x_m", &G::lidar_x_m, "m", -2, 6, 2.14, "Lidar ahead of the rear axle"),
       real("lidar_y_m", &G::lidar_y_m, "m", -2, 2, 0, "Lidar left of the centre line"),
       real("lidar_z_m", &G::lidar_z_m, "m", 0.1, 3, 1.225, "Lidar above the ground"),
       real("imu_x_m", &G::imu_x_m, "m", -2, 5, 0.74, "IMU ahead of the rear axle"),
       real("imu_y_m", &G::imu_y_m, "m", -2, 2, 0, "IMU left of the centre line"),
       real("imu_z_m", &G::imu_z_m, "m", 0, 3, 0.3, "IMU above the ground")}};
  return section;
}

void check_vehicle_geometry(const VehicleGeometry& g) {
  const auto within = [&](double x_m, const char* key) {
    if (x_m <= 0 || x_m >= g.wheelbase_m) {
      throw std::invalid_argument(std::string("vehicle.") + key + " = " + std::to_string(x_m) +
                                  " m must lie between the axles (0 < x < vehicle.wheelbase_m = " +
                                  std::to_string(g.wheelbase_m) + ")");
    }
  };
  within(g.cg_x_m, "cg_x_m");
  within(g.antenna_x_m, "antenna_x_m");
}

}  // namespace fsae::config
