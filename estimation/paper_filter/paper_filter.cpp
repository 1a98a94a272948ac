#include "estimation/paper_filter/paper_filter.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace fsae::estimation {

const config::Section<PaperFilterParams>& paper_filter_section() {
  using P = PaperFilterParams;
  // The original's values (BoeingKalman.cpp via original-system.md §4.2).
  static const config::Section<P> section{
      "estimation.paper_filter",
      {
          config::real("va_q_pos", &P::va_q_pos, "m^2", 1e-9, 1e3, 0.1, "VA process noise, pos"),
          config::real("va_q_vel", &P::va_q_vel, "m^2/s^2", 1e-9, 1e3, 0.01,
                       "VA process noise, velocity"),
          config::real("va_q_acc", &P::va_q_acc, "m^2/s^4", 1e-9, 1e3, 0.001,
                       "VA process noise, acceleration"),
          config::real("va_r_vel", &P::va_r_vel, "m^2/s^2", 1e-9, 1e3, 0.05,
                       "VA measurement noise, GPS velocity"),
          config::real("va_r_acc", &P::va_r_acc, "m^2/s^4", 1e-9, 1e3, 0.01,
                       "VA measurement noise, mean IMU acceleration"),
          config::real("pv_q_pos", &P::pv_q_pos, "m^2", 1e-9, 1e3, 0.1, "PV process noise, pos"),
          config::real("pv_q_vel", &P::pv_q_vel, "m^2/s^2", 1e-9, 1e3, 0.01,
                       "PV process noise, velocity"),
          config::real("pv_r_pos", &P::pv_r_pos, "m^2", 1e-9, 1e3, 5.0,
                       "PV measurement noise, GPS position"),
          config::real("pv_r_vel", &P::pv_r_vel, "m^2/s^2", 1e-9, 1e3, 0.01,
                       "PV measurement noise, stage-1 velocity"),
          config::real("p0", &P::p0, "", 1e-6, 1e6, 10.0, "Initial variance of every state"),
          config::real("max_dt_s", &P::max_dt_s, "s", 0.01, 10.0, 1.0,
                       "A longer gap between fixes restarts the filter at the fix"),
      }};
  return section;
}

PaperFilter::PaperFilter(const PaperFilterParams& params) : params_(params) {
  for (Axis& a : axes_) {
    a.va_p = Eigen::Matrix3d::Identity() * params_.p0;
    a.pv_p = Eigen::Matrix2d::Identity() * params_.p0;
  }
}

void PaperFilter::on_accel(std::int64_t /*now_ns*/, double a_east_mps2,
                           double a_north_mps2) noexcept {
  accel_sum_[0] += a_east_mps2;
  accel_sum_[1] += a_north_mps2;
  ++accel_count_;
}

void PaperFilter::step_axis(Axis& axis, double dt, double pos, double vel,
                            double acc) const noexcept {
  // Stage 1: constant acceleration, measuring velocity and acceleration.
  Eigen::Matrix3d f;
  f << 1, dt, 0.5 * dt * dt, 0, 1, dt, 0, 0, 1;
  const Eigen::Vector3d q(params_.va_q_pos, params_.va_q_vel, params_.va_q_acc);
  axis.va_x = f * axis.va_x;
  axis.va_p = f * axis.va_p * f.transpose();
  axis.va_p.diagonal() += q;
  Eigen::Matrix<double, 2, 3> h1;
  h1 << 0, 1, 0, 0, 0, 1;
  const Eigen::Vector2d z1(vel, acc);
  Eigen::Matrix2d s1 = h1 * axis.va_p * h1.transpose();
  s1(0, 0) += params_.va_r_vel;
  s1(1, 1) += params_.va_r_acc;
  const Eigen::Matrix<double, 3, 2> k1 = axis.va_p * h1.transpose() * s1.inverse();
  axis.va_x += k1 * (z1 - h1 * axis.va_x);
  axis.va_p = (Eigen::Matrix3d::Identity() - k1 * h1) * axis.va_p;

  // Stage 2: constant velocity, measuring the GPS position and stage 1's velocity.
  Eigen::Matrix2d g;
  g << 1, dt, 0, 1;
  axis.pv_x = g * axis.pv_x;
  axis.pv_p = g * axis.pv_p * g.transpose();
  axis.pv_p(0, 0) += params_.pv_q_pos;
  axis.pv_p(1, 1) += params_.pv_q_vel;
  const Eigen::Vector2d z2(pos, axis.va_x(1));
  Eigen::Matrix2d s2 = axis.pv_p;
  s2(0, 0) += params_.pv_r_pos;
  s2(1, 1) += params_.pv_r_vel;
  const Eigen::Matrix2d k2 = axis.pv_p * s2.inverse();
  axis.pv_x += k2 * (z2 - axis.pv_x);
  axis.pv_p = (Eigen::Matrix2d::Identity() - k2) * axis.pv_p;
}

PaperFilterOutput PaperFilter::on_gps(std::int64_t fix_ns, double east_m, double north_m,
                                      double v_east_mps, double v_north_mps) noexcept {
  const double dt = static_cast<double>(fix_ns - last_fix_ns_) * 1e-9;
  const double pos[2] = {east_m, north_m};
  const double vel[2] = {v_east_mps, v_north_mps};
  if (!initialised_ || dt <= 0 || dt > params_.max_dt_s) {
    for (std::size_t i = 0; i < 2; ++i) {  // (re)start at the fix
      axes_[i].va_x = Eigen::Vector3d(pos[i], vel[i], 0);
      axes_[i].va_p = Eigen::Matrix3d::Identity() * params_.p0;
      axes_[i].pv_x = Eigen::Vector2d(pos[i], vel[i]);
      axes_[i].pv_p = Eigen::Matrix2d::Identity() * params_.p0;
    }
    initialised_ = true;
  } else {
    for (std::size_t i = 0; i < 2; ++i) {
      const double acc = accel_count_ > 0 ? accel_sum_[i] / accel_count_ : axes_[i].va_x(2);
      step_axis(axes_[i], dt, pos[i], vel[i], acc);
    }
  }
  accel_sum_ = {0, 0};
  accel_count_ = 0;
  last_fix_ns_ = fix_ns;
  return estimate(fix_ns);
}

PaperFilterOutput PaperFilter::estimate(std::int64_t now_ns) const noexcept {
  PaperFilterOutput out;
  out.time_ns = now_ns;
  out.initialised = initialised_;
  if (!initialised_) return out;
  // Extrapolate from the last fix with stage 1's velocity and acceleration (the predictive
  // part the paper's trajectory used).
  const double tau =
      std::clamp(static_cast<double>(now_ns - last_fix_ns_) * 1e-9, 0.0, params_.max_dt_s);
  double p[2], v[2];
  for (std::size_t i = 0; i < 2; ++i) {
    const double a = axes_[i].va_x(2);
    p[i] = axes_[i].pv_x(0) + axes_[i].pv_x(1) * tau + 0.5 * a * tau * tau;
    v[i] = axes_[i].pv_x(1) + a * tau;
  }
  out.east_m = p[0];
  out.north_m = p[1];
  out.v_east_mps = v[0];
  out.v_north_mps = v[1];
  out.pos_sigma_m = std::sqrt(std::max(axes_[0].pv_p(0, 0), axes_[1].pv_p(0, 0)));
  return out;
}

}  // namespace fsae::estimation
