#pragma once
// Inputs and outputs of the error-state EKF, in the estimation library's own types so that it
// compiles with no driver header in scope (style.md §1); control/app adapts the drivers'
// messages to these. Body frame: x forward, y right, z down (FRD); the local frame is ENU for
// positions and velocities, headings are compass radians (angles.hpp).

#include <cstdint>
#include <optional>

namespace fsae::estimation {

struct ImuInput {
  std::int64_t time_ns = 0;          // CLOCK_MONOTONIC at arrival
  double gyro_radps[3] = {0, 0, 0};  // body FRD rates
  double accel_mps2[3] = {0, 0, 0};  // specific force, body FRD (at rest, level: 0, 0, -g)
  double roll_rad = 0;               // from the IMU's own orientation (trusted)
  double pitch_rad = 0;
  std::optional<double> heading_rad;  // the IMU's magnetic heading, if it sends one
};

struct GpsInput {
  std::int64_t rx_time_ns = 0;  // arrival of the fix's last sentence; latency is subtracted
  double east_m = 0;            // antenna, map frame
  double north_m = 0;
  double speed_mps = 0;
  std::optional<double> course_rad;  // empty at standstill
  int fix_quality = 0;               // GGA: 0 none, 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float
  int num_sats = 0;
  double hdop = 99;
  std::optional<double> pos_sigma_m;  // GST horizontal 1-sigma, when the receiver sends GST
  double steer_rad = 0;               // front wheel angle then, clockwise positive
};

struct NavEstimate {
  std::int64_t time_ns = 0;
  double east_m = 0, north_m = 0;  // the antenna's position
  double v_east_mps = 0, v_north_mps = 0;
  double speed_mps = 0;
  double heading_rad = 0;  // compass, [0, 2 pi)
  double yaw_rate_radps = 0;
  // 1-sigma uncertainties from the covariance at the filter's horizon.
  double pos_sigma_m = 0;  // the larger of the east and north sigmas
  double vel_sigma_mps = 0;
  double heading_sigma_rad = 0;
  double gyro_bias_radps = 0;
  double heading_bias_rad = 0;  // the IMU's magnetic heading error, when estimated
  // Health (style.md §10: flags read false when healthy).
  bool not_initialised = true;
  bool imu_stale = true;
  bool gps_stale = true;  // no GPS fix fused within gps_stale_after_s: dead reckoning
  [[nodiscard]] bool stale() const noexcept { return not_initialised || imu_stale || gps_stale; }
};

struct EskfCounters {
  std::uint64_t imu_samples = 0;
  std::uint64_t gps_fixes = 0;
  std::uint64_t gps_rejected_quality = 0;  // below the quality gate: never used
  std::uint64_t pos_rejected = 0;          // failed the chi-square gate
  std::uint64_t vel_rejected = 0;
  std::uint64_t heading_rejected = 0;
  std::uint64_t resets = 0;      // position reset to GPS after a persistent rejection (a glitch)
  std::uint64_t late_fixes = 0;  // older than the filter's horizon: fused late
  std::uint64_t imu_gaps = 0;    // a gap longer than max_imu_dt_s: not integrated across
};

}  // namespace fsae::estimation
