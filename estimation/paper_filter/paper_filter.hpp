#pragma once
// The paper's position and velocity filter (§3.2), as the original ran it (original-system.md
// §4.2) but with each step's real dt instead of a fixed 0.2 s: per axis (east, north), two
// cascaded linear Kalman filters on a free-body model.
//  1. VA: state [p, v, a], constant acceleration; measures the GPS velocity on this axis and
//     the mean IMU acceleration (NED, from the rotation matrix) since the previous fix.
//  2. PV: state [p, v], constant velocity; measures the GPS position and stage 1's velocity.
// Between fixes the estimate is extrapolated with stage 1's velocity and acceleration. The
// original's Q, R and P0 are the defaults. Pure, allocation-free, time passed in.

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "config/params.hpp"

namespace fsae::estimation {

struct PaperFilterParams {
  double va_q_pos, va_q_vel, va_q_acc;
  double va_r_vel, va_r_acc;
  double pv_q_pos, pv_q_vel;
  double pv_r_pos, pv_r_vel;
  double p0;
  double max_dt_s;
};

const config::Section<PaperFilterParams>& paper_filter_section();

struct PaperFilterOutput {
  std::int64_t time_ns = 0;
  double east_m = 0, north_m = 0;
  double v_east_mps = 0, v_north_mps = 0;
  double pos_sigma_m = 0;  // from stage 2's position variances (larger axis)
  bool initialised = false;
};

class PaperFilter {
 public:
  explicit PaperFilter(const PaperFilterParams& params);

  // An IMU acceleration in the local level frame (east, north), gravity removed.
  void on_accel(std::int64_t now_ns, double a_east_mps2, double a_north_mps2) noexcept;
  // A GPS fix: position in the map frame and the velocity from its speed and course.
  PaperFilterOutput on_gps(std::int64_t fix_ns, double east_m, double north_m, double v_east_mps,
                           double v_north_mps) noexcept;
  [[nodiscard]] PaperFilterOutput estimate(std::int64_t now_ns) const noexcept;

 private:
  struct Axis {
    Eigen::Vector3d va_x = Eigen::Vector3d::Zero();
    Eigen::Matrix3d va_p;
    Eigen::Vector2d pv_x = Eigen::Vector2d::Zero();
    Eigen::Matrix2d pv_p;
  };
  void step_axis(Axis& axis, double dt, double pos, double vel, double acc) const noexcept;

  PaperFilterParams params_;
  std::array<Axis, 2> axes_{};  // east, north
  std::array<double, 2> accel_sum_{};
  int accel_count_ = 0;
  std::int64_t last_fix_ns_ = 0;
  bool initialised_ = false;
};

}  // namespace fsae::estimation
