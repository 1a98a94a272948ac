#include "estimation/heading/heading_params.hpp"

#include <stdexcept>

#include "estimation/angles.hpp"

namespace fsae::estimation {

const config::Section<HeadingParams>& heading_section() {
  using P = HeadingParams;
  // Default knots from Elmenreich's w_G = 1/(1 + σ_G²/σ_I²) with σ_I = 2.6° (the paper's IMU
  // figure) and a GPS course noise of about 7.5°·(1 m/s / v), the shape of the paper's Figure 2;
  // zero weight up to 0.25 m/s as the paper did. A team replaces them with its own bins.
  static const config::Section<P> section{
      "estimation.heading",
      {
          config::text("gps_weight_table", &P::gps_weight_table,
                       "0.25:0, 1:0.11, 2:0.32, 3:0.52, 5:0.75, 10:0.92, 20:0.98", {},
                       "GPS course weight against speed, speed_mps:weight knots"),
          config::real("gps_min_speed_mps", &P::gps_min_speed_mps, "m/s", 0.0, 5.0, 0.25,
                       "Below this speed the GPS course gets no weight (paper: 0.25)"),
          config::real("imu_heading_sigma_deg", &P::imu_heading_sigma_deg, "deg", 0.01, 45.0, 2.6,
                       "Standard deviation of the IMU heading (paper: 2.6 mean deviation)"),
          config::real("stale_after_s", &P::stale_after_s, "s", 0.01, 10.0, 0.5,
                       "The heading is stale when no IMU heading came for this long"),
      }};
  return section;
}

HeadingConfig make_heading_config(const HeadingParams& params) {
  HeadingConfig c{
      WeightTable::parse(params.gps_weight_table, "estimation.heading.gps_weight_table")};
  if (params.antenna_from_rear_axle_m > params.wheelbase_m) {
    throw std::invalid_argument("the GPS antenna, " +
                                std::to_string(params.antenna_from_rear_axle_m) +
                                " m ahead of the rear axle, is beyond the front axle "
                                "(vehicle.wheelbase_m = " +
                                std::to_string(params.wheelbase_m) + ")");
  }
  c.gps_min_speed_mps = params.gps_min_speed_mps;
  c.imu_heading_sigma_rad = params.imu_heading_sigma_deg * kDegToRad;
  c.wheelbase_m = params.wheelbase_m;
  c.antenna_from_rear_axle_m = params.antenna_from_rear_axle_m;
  c.stale_after_ns = static_cast<std::int64_t>(params.stale_after_s * 1e9);
  return c;
}

}  // namespace fsae::estimation
