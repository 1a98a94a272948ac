#pragma once
// [estimation.eskf]: the error-state EKF's noise model, gates, quality check and latency.

#include <cstdint>

#include "config/params.hpp"
#include "config/vehicle_geometry.hpp"

namespace fsae::estimation {

struct EskfParams {
  double gps_latency_s;
  double horizon_delay_s;
  double accel_noise_mps2;
  double gyro_noise_radps;
  double gyro_bias_rw;
  double accel_bias_rw;
  bool estimate_heading_bias;
  double heading_bias_rw_deg;
  double imu_heading_sigma_deg;
  double imu_heading_interval_s;
  double gps_vel_sigma_mps;
  double gps_uere_m;
  double gps_pos_sigma_floor_m;
  double rtk_pos_sigma_m;
  double nhc_sigma_mps;
  double nhc_tyre_compliance_s2pm;
  // From [vehicle] (config/vehicle_geometry.hpp), declared once there; car/cycle sets them.
  double wheelbase_m = config::default_vehicle_geometry().wheelbase_m;
  double antenna_from_rear_axle_m = config::default_vehicle_geometry().antenna_from_rear_axle_m();
  double gate_pos_chi2;
  double gate_vel_chi2;
  double gate_heading_chi2;
  double reset_after_s;
  int min_sats;
  double max_hdop;
  int good_fixes_required;
  double gps_stale_after_s;
  double imu_stale_after_s;
  double max_imu_dt_s;
  double min_course_speed_mps;
  // The initial uncertainty (1 sigma) of the states the first fix does not measure.
  double init_vel_sigma_mps;
  double init_course_heading_sigma_deg;
  double init_heading_bias_sigma_deg;
  double init_gyro_bias_sigma_radps;
  double init_accel_bias_sigma_mps2;
};

const config::Section<EskfParams>& eskf_section();

// Throws std::invalid_argument naming the keys when values do not fit together (a filter
// horizon shorter than the GPS latency it must wait for).
void check_eskf_params(const EskfParams& params);

}  // namespace fsae::estimation
