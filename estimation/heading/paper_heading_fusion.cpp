#include "estimation/heading/paper_heading_fusion.hpp"

#include <cmath>

#include "estimation/angles.hpp"

namespace fsae::estimation {

double PaperHeadingFusion::heading_from_course(double course_rad, double steer_rad) const noexcept {
  const double slip =
      std::atan(config_.antenna_from_rear_axle_m * std::tan(steer_rad) / config_.wheelbase_m);
  return wrap_two_pi(course_rad - slip);
}

HeadingEstimate PaperHeadingFusion::on_imu_heading(std::int64_t now_ns,
                                                   double imu_heading_rad) noexcept {
  // The first IMU heading after a GPS-only fix anchors the interpolation there.
  if (!have_imu_ && have_fix_) imu_at_fix_rad_ = imu_heading_rad;
  have_imu_ = true;
  last_imu_ns_ = now_ns;
  imu_now_rad_ = imu_heading_rad;
  return estimate(now_ns);
}

HeadingEstimate PaperHeadingFusion::on_gps(const GpsCourseInput& fix) noexcept {
  const bool usable = fix.course_rad.has_value() && fix.speed_mps >= config_.gps_min_speed_mps;
  const double w = usable ? config_.gps_weight.at(fix.speed_mps) : 0.0;
  const double sigma_i = config_.imu_heading_sigma_rad;
  if (!have_imu_) {
    if (!usable) return estimate(fix.time_ns);  // nothing to say yet
    // GPS alone until the IMU speaks: its own variance from w = σI²/(σG²+σI²).
    fused_at_fix_rad_ = heading_from_course(*fix.course_rad, fix.steer_rad);
    sigma_at_fix_rad_ = w > 0 ? sigma_i * std::sqrt((1.0 - w) / w) : sigma_i;
    gps_weight_ = 1.0;
  } else {
    const double from_gps =
        usable ? heading_from_course(*fix.course_rad, fix.steer_rad) : imu_now_rad_;
    // Blend on the circle: the IMU heading moved by w of the signed difference (paper eq. 1).
    fused_at_fix_rad_ = wrap_two_pi(imu_now_rad_ + w * angle_diff(from_gps, imu_now_rad_));
    // σ_Z² = 1/(1/σG² + 1/σI²) = σI² (1 − w) (paper eq. 2).
    sigma_at_fix_rad_ = sigma_i * std::sqrt(1.0 - w);
    imu_at_fix_rad_ = imu_now_rad_;
    gps_weight_ = w;
  }
  have_fix_ = true;
  return estimate(fix.time_ns);
}

HeadingEstimate PaperHeadingFusion::estimate(std::int64_t now_ns) const noexcept {
  HeadingEstimate e;
  e.time_ns = now_ns;
  e.gps_weight = gps_weight_;
  e.stale = !have_imu_ || now_ns - last_imu_ns_ > config_.stale_after_ns;
  if (have_fix_ && have_imu_) {
    // Between fixes: the fused heading at the fix, moved by the IMU's turn since then.
    e.heading_rad = wrap_two_pi(fused_at_fix_rad_ + angle_diff(imu_now_rad_, imu_at_fix_rad_));
    e.sigma_rad = sigma_at_fix_rad_;
  } else if (have_fix_) {
    e.heading_rad = fused_at_fix_rad_;
    e.sigma_rad = sigma_at_fix_rad_;
  } else if (have_imu_) {
    e.heading_rad = wrap_two_pi(imu_now_rad_);
    e.sigma_rad = config_.imu_heading_sigma_rad;
  }
  return e;
}

}  // namespace fsae::estimation
