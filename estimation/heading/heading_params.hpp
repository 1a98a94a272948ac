#pragma once
// [estimation.heading]: the paper's heading fusion (§3.2) and the geometry of its steering
// correction.

#include <string>

#include "config/params.hpp"
#include "config/vehicle_geometry.hpp"
#include "estimation/heading/weight_table.hpp"

namespace fsae::estimation {

struct HeadingParams {
  std::string gps_weight_table;
  double gps_min_speed_mps;
  double imu_heading_sigma_deg;
  // From [vehicle] (config/vehicle_geometry.hpp), declared once there; car/cycle sets them.
  double wheelbase_m = config::default_vehicle_geometry().wheelbase_m;
  double antenna_from_rear_axle_m = config::default_vehicle_geometry().antenna_from_rear_axle_m();
  double stale_after_s;
};

const config::Section<HeadingParams>& heading_section();

// What the fusion runs on: the parsed table and the other values, checked together.
struct HeadingConfig {
  WeightTable gps_weight;
  double gps_min_speed_mps = 0.25;
  double imu_heading_sigma_rad = 0.0454;
  double wheelbase_m = 1.6;
  double antenna_from_rear_axle_m = 0.8;
  std::int64_t stale_after_ns = 500'000'000;
};

// Throws std::invalid_argument naming the key (a bad table, an antenna off the wheelbase).
[[nodiscard]] HeadingConfig make_heading_config(const HeadingParams& params);

}  // namespace fsae::estimation
