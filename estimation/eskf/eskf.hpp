#pragma once
// Our position, velocity and heading filter: a planar error-state EKF (PX4 EKF2's structure,
// research/estimation-control.md §1.2, cut to a ground vehicle).
//
// Nominal state: antenna position and velocity (ENU), compass heading, gyro bias (yaw axis),
// accelerometer bias (body x, y) and, optionally, the IMU's magnetic heading error. The IMU
// drives the prediction with each sample's real dt, its acceleration levelled by the IMU's own
// roll and pitch. Measurements: GPS position and velocity (their noise from fix type, HDOP or
// GST), the IMU heading (rate-limited, through its bias state), and a lateral-velocity
// constraint (a car does not slide sideways beyond its kinematic slip) that makes the heading
// observable from GPS velocity. Each measurement passes a chi-square innovation gate; GPS
// positions rejected for reset_after_s reset the position (recovery after a glitch).
//
// GPS latency: the filter runs horizon_delay_s behind the newest IMU sample, and a fix is fused
// at its measurement time (arrival minus gps_latency_s); estimate(now) carries the horizon state
// to now through the buffered IMU samples (PX4's delayed-horizon fusion with an output
// predictor). Pure, allocation-free, time passed in.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>

#include "estimation/eskf/eskf_params.hpp"
#include "estimation/eskf/eskf_types.hpp"

namespace fsae::estimation {

class Eskf {
 public:
  static constexpr int kStates = 9;  // δp(2) δv(2) δψ δb_g δb_a(2) δb_ψ
  using Vector = Eigen::Matrix<double, kStates, 1>;
  using Matrix = Eigen::Matrix<double, kStates, kStates>;

  explicit Eskf(const EskfParams& params);  // throws as check_eskf_params

  void on_imu(const ImuInput& sample) noexcept;
  void on_gps(const GpsInput& fix) noexcept;
  [[nodiscard]] NavEstimate estimate(std::int64_t now_ns) const noexcept;
  [[nodiscard]] const EskfCounters& counters() const noexcept { return counters_; }

 private:
  struct Nominal {
    double east_m = 0, north_m = 0, v_east_mps = 0, v_north_mps = 0;
    double heading_rad = 0;  // compass: clockwise from north, [0, 2 pi)
    double gyro_bias_radps = 0, accel_bias_x_mps2 = 0, accel_bias_y_mps2 = 0;
    double heading_bias_rad = 0;  // the IMU's magnetic heading error
  };
  struct QueuedFix {
    std::int64_t meas_ns = 0;
    GpsInput fix;
  };
  static constexpr std::size_t kImuCapacity = 256;
  static constexpr std::size_t kFixCapacity = 16;

  void advance_to(std::int64_t horizon_ns) noexcept;
  void process_imu(const ImuInput& s) noexcept;
  void fuse_due_fixes(std::int64_t up_to_ns) noexcept;
  void fuse_fix(const GpsInput& fix, std::int64_t meas_ns) noexcept;
  void initialise(const GpsInput& fix, std::int64_t meas_ns) noexcept;
  void reset_position(const GpsInput& fix, double sigma_m) noexcept;
  [[nodiscard]] bool passes_quality(const GpsInput& fix) const noexcept;
  [[nodiscard]] double position_sigma(const GpsInput& fix) const noexcept;
  template <int M>
  bool update(const Eigen::Matrix<double, M, kStates>& h, const Eigen::Matrix<double, M, 1>& nu,
              const Eigen::Matrix<double, M, M>& r, double gate) noexcept;
  void inject(const Vector& dx) noexcept;
  static void propagate(Nominal& x, const ImuInput& s, double dt) noexcept;

  EskfParams params_;
  std::int64_t delay_ns_;
  std::int64_t latency_ns_;
  Nominal x_;
  Matrix p_ = Matrix::Zero();
  bool initialised_ = false;
  std::int64_t filter_ns_ = 0;  // time of x_ (the horizon)
  bool have_imu_ = false;
  ImuInput last_processed_{};
  std::int64_t newest_imu_ns_ = 0;
  std::int64_t last_heading_fuse_ns_ = 0;
  std::int64_t last_fused_fix_ns_ = 0;
  std::int64_t rejecting_since_ns_ = -1;
  int good_fixes_ = 0;
  std::array<ImuInput, kImuCapacity> imu_{};
  std::size_t imu_head_ = 0, imu_count_ = 0;  // buffered, not yet processed
  std::array<QueuedFix, kFixCapacity> fixes_{};
  std::size_t fix_head_ = 0, fix_count_ = 0;
  EskfCounters counters_;
};

}  // namespace fsae::estimation
