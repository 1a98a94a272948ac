#include "estimation/eskf/eskf.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "estimation/angles.hpp"

namespace fsae::estimation {
namespace {

constexpr int kPe = 0, kPn = 1, kVe = 2, kVn = 3, kPsi = 4, kBg = 5, kBax = 6, kBay = 7, kBpsi = 8;

std::int64_t to_ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}

// Specific force levelled by roll and pitch (C = Ry(pitch)·Rx(roll), FRD): its horizontal part
// is the acceleration along the body's forward and right axes projected on the ground plane.
void level_accel(const ImuInput& s, double& a_fwd, double& a_right) noexcept {
  const double sr = std::sin(s.roll_rad), cr = std::cos(s.roll_rad);
  const double sp = std::sin(s.pitch_rad), cp = std::cos(s.pitch_rad);
  const double* f = s.accel_mps2;
  a_fwd = cp * f[0] + sp * sr * f[1] + sp * cr * f[2];
  a_right = cr * f[1] - sr * f[2];
}

// Heading rate about the local vertical from body rates (ZYX Euler kinematics).
double heading_rate(const ImuInput& s) noexcept {
  const double cp = std::max(std::cos(s.pitch_rad), 0.1);
  return (s.gyro_radps[1] * std::sin(s.roll_rad) + s.gyro_radps[2] * std::cos(s.roll_rad)) / cp;
}

}  // namespace

Eskf::Eskf(const EskfParams& params)
    : params_(params),
      delay_ns_(to_ns(params.horizon_delay_s)),
      latency_ns_(to_ns(params.gps_latency_s)) {
  check_eskf_params(params);
}

void Eskf::propagate(Nominal& x, const ImuInput& s, double dt) noexcept {
  double a_fwd = 0, a_right = 0;
  level_accel(s, a_fwd, a_right);
  a_fwd -= x.accel_bias_x_mps2;
  a_right -= x.accel_bias_y_mps2;
  const double rate = heading_rate(s) - x.gyro_bias_radps;
  const double mid = x.heading_rad + 0.5 * rate * dt;  // midpoint heading: exact for a steady turn
  const double a_e = std::sin(mid) * a_fwd + std::cos(mid) * a_right;
  const double a_n = std::cos(mid) * a_fwd - std::sin(mid) * a_right;
  x.east_m += x.v_east_mps * dt + 0.5 * a_e * dt * dt;
  x.north_m += x.v_north_mps * dt + 0.5 * a_n * dt * dt;
  x.v_east_mps += a_e * dt;
  x.v_north_mps += a_n * dt;
  x.heading_rad = wrap_two_pi(x.heading_rad + rate * dt);
}

void Eskf::on_imu(const ImuInput& sample) noexcept {
  ++counters_.imu_samples;
  newest_imu_ns_ = std::max(newest_imu_ns_, sample.time_ns);
  if (imu_count_ == kImuCapacity) {  // horizon longer than the buffer: process the oldest now
    const ImuInput oldest = imu_[imu_head_];
    imu_head_ = (imu_head_ + 1) % kImuCapacity;
    --imu_count_;
    process_imu(oldest);
  }
  imu_[(imu_head_ + imu_count_) % kImuCapacity] = sample;
  ++imu_count_;
  advance_to(sample.time_ns - delay_ns_);
}

void Eskf::on_gps(const GpsInput& fix) noexcept {
  ++counters_.gps_fixes;
  const std::int64_t meas_ns = fix.rx_time_ns - latency_ns_;
  if (have_imu_ && meas_ns <= filter_ns_) {
    ++counters_.late_fixes;  // older than the horizon: fused now, a little late
    fuse_fix(fix, meas_ns);
    return;
  }
  if (fix_count_ == kFixCapacity) {
    const QueuedFix oldest = fixes_[fix_head_];
    fix_head_ = (fix_head_ + 1) % kFixCapacity;
    --fix_count_;
    fuse_fix(oldest.fix, oldest.meas_ns);
  }
  fixes_[(fix_head_ + fix_count_) % kFixCapacity] = {meas_ns, fix};
  ++fix_count_;
}

void Eskf::advance_to(std::int64_t horizon_ns) noexcept {
  while (imu_count_ > 0 && imu_[imu_head_].time_ns <= horizon_ns) {
    const ImuInput s = imu_[imu_head_];
    imu_head_ = (imu_head_ + 1) % kImuCapacity;
    --imu_count_;
    process_imu(s);
  }
}

void Eskf::fuse_due_fixes(std::int64_t up_to_ns) noexcept {
  while (fix_count_ > 0 && fixes_[fix_head_].meas_ns <= up_to_ns) {
    const QueuedFix q = fixes_[fix_head_];
    fix_head_ = (fix_head_ + 1) % kFixCapacity;
    --fix_count_;
    fuse_fix(q.fix, q.meas_ns);
  }
}

void Eskf::process_imu(const ImuInput& s) noexcept {
  if (!have_imu_) {
    have_imu_ = true;
    filter_ns_ = s.time_ns;
    last_processed_ = s;
    return;
  }
  const double dt = static_cast<double>(s.time_ns - filter_ns_) * 1e-9;
  if (dt <= 0) return;  // a repeated or out-of-order sample
  if (dt > params_.max_imu_dt_s) {
    // A gap (a lost IMU): do not integrate blindly across it, but let the uncertainty grow.
    ++counters_.imu_gaps;
    if (initialised_) {
      p_(kVe, kVe) += params_.accel_noise_mps2 * params_.accel_noise_mps2 * dt;
      p_(kVn, kVn) += params_.accel_noise_mps2 * params_.accel_noise_mps2 * dt;
      p_(kPsi, kPsi) += params_.gyro_noise_radps * params_.gyro_noise_radps * dt;
    }
  } else if (initialised_) {
    double a_fwd = 0, a_right = 0;
    level_accel(s, a_fwd, a_right);
    a_fwd -= x_.accel_bias_x_mps2;
    a_right -= x_.accel_bias_y_mps2;
    const double sh = std::sin(x_.heading_rad), ch = std::cos(x_.heading_rad);
    const double a_e = sh * a_fwd + ch * a_right;
    const double a_n = ch * a_fwd - sh * a_right;
    Matrix f = Matrix::Identity();
    f(kPe, kVe) = dt;
    f(kPn, kVn) = dt;
    f(kVe, kPsi) = a_n * dt;  // d(a_e)/d(heading)
    f(kVn, kPsi) = -a_e * dt;
    f(kVe, kBax) = -sh * dt;
    f(kVe, kBay) = -ch * dt;
    f(kVn, kBax) = -ch * dt;
    f(kVn, kBay) = sh * dt;
    f(kPsi, kBg) = -dt;
    p_ = f * p_ * f.transpose();
    const double qa = params_.accel_noise_mps2 * params_.accel_noise_mps2 * dt;
    p_(kVe, kVe) += qa;
    p_(kVn, kVn) += qa;
    p_(kPsi, kPsi) += params_.gyro_noise_radps * params_.gyro_noise_radps * dt;
    p_(kBg, kBg) += params_.gyro_bias_rw * params_.gyro_bias_rw * dt;
    p_(kBax, kBax) += params_.accel_bias_rw * params_.accel_bias_rw * dt;
    p_(kBay, kBay) += params_.accel_bias_rw * params_.accel_bias_rw * dt;
    if (params_.estimate_heading_bias) {
      const double rw = params_.heading_bias_rw_deg * kDegToRad;
      p_(kBpsi, kBpsi) += rw * rw * dt;
    }
    propagate(x_, s, dt);
  }
  filter_ns_ = s.time_ns;
  last_processed_ = s;
  if (initialised_ && s.heading_rad &&
      s.time_ns - last_heading_fuse_ns_ >= to_ns(params_.imu_heading_interval_s)) {
    last_heading_fuse_ns_ = s.time_ns;
    Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
    h(0, kPsi) = 1;
    h(0, kBpsi) = 1;
    const double sigma = params_.imu_heading_sigma_deg * kDegToRad;
    Eigen::Matrix<double, 1, 1> nu(
        angle_diff(*s.heading_rad, x_.heading_rad + x_.heading_bias_rad));
    Eigen::Matrix<double, 1, 1> r(sigma * sigma);
    if (!update<1>(h, nu, r, params_.gate_heading_chi2)) ++counters_.heading_rejected;
  }
  fuse_due_fixes(filter_ns_);
}

bool Eskf::passes_quality(const GpsInput& fix) const noexcept {
  return fix.fix_quality >= 1 && fix.num_sats >= params_.min_sats && fix.hdop <= params_.max_hdop &&
         std::isfinite(fix.east_m) && std::isfinite(fix.north_m) && std::isfinite(fix.speed_mps);
}

double Eskf::position_sigma(const GpsInput& fix) const noexcept {
  const bool rtk_fixed = fix.fix_quality == 4;
  const double floor = rtk_fixed ? 0.5 * params_.rtk_pos_sigma_m : params_.gps_pos_sigma_floor_m;
  if (fix.pos_sigma_m) return std::max(*fix.pos_sigma_m, floor);
  if (rtk_fixed) return params_.rtk_pos_sigma_m;
  if (fix.fix_quality == 5) return 10.0 * params_.rtk_pos_sigma_m;  // RTK float: decimetres
  return std::max(floor, fix.hdop * params_.gps_uere_m);
}

void Eskf::initialise(const GpsInput& fix, std::int64_t meas_ns) noexcept {
  const double sigma = position_sigma(fix);
  x_ = Nominal{};
  x_.east_m = fix.east_m;
  x_.north_m = fix.north_m;
  p_ = Matrix::Zero();
  p_(kPe, kPe) = p_(kPn, kPn) = sigma * sigma;
  const bool moving = fix.course_rad && fix.speed_mps >= params_.min_course_speed_mps;
  double heading_var = kPi * kPi;  // nothing known about the heading yet
  if (last_processed_.heading_rad) {
    // The IMU's heading is the heading plus its (unknown) magnetic error: ψ = z − b_ψ.
    x_.heading_rad = wrap_two_pi(*last_processed_.heading_rad);
    const double s_imu = params_.imu_heading_sigma_deg * kDegToRad;
    const double s_bias =
        params_.estimate_heading_bias ? params_.init_heading_bias_sigma_deg * kDegToRad : 0.0;
    heading_var = s_imu * s_imu + s_bias * s_bias;
    p_(kBpsi, kBpsi) = s_bias * s_bias;
    p_(kPsi, kBpsi) = p_(kBpsi, kPsi) = -s_bias * s_bias;
  } else if (moving) {
    x_.heading_rad = wrap_two_pi(*fix.course_rad);
    heading_var = std::pow(params_.init_course_heading_sigma_deg * kDegToRad, 2);
  }
  p_(kPsi, kPsi) = heading_var;
  if (moving) {
    x_.v_east_mps = fix.speed_mps * std::sin(*fix.course_rad);
    x_.v_north_mps = fix.speed_mps * std::cos(*fix.course_rad);
    p_(kVe, kVe) = p_(kVn, kVn) = params_.gps_vel_sigma_mps * params_.gps_vel_sigma_mps;
  } else {
    p_(kVe, kVe) = p_(kVn, kVn) = std::pow(params_.init_vel_sigma_mps, 2);
  }
  p_(kBg, kBg) = std::pow(params_.init_gyro_bias_sigma_radps, 2);
  p_(kBax, kBax) = p_(kBay, kBay) = std::pow(params_.init_accel_bias_sigma_mps2, 2);
  initialised_ = true;
  last_fused_fix_ns_ = meas_ns;
  last_heading_fuse_ns_ = filter_ns_;
}

void Eskf::reset_position(const GpsInput& fix, double sigma_m) noexcept {
  x_.east_m = fix.east_m;
  x_.north_m = fix.north_m;
  for (const int i : {kPe, kPn}) {
    p_.row(i).setZero();
    p_.col(i).setZero();
    p_(i, i) = sigma_m * sigma_m;
  }
}

template <int M>
bool Eskf::update(const Eigen::Matrix<double, M, kStates>& h, const Eigen::Matrix<double, M, 1>& nu,
                  const Eigen::Matrix<double, M, M>& r, double gate) noexcept {
  const Eigen::Matrix<double, M, M> s = h * p_ * h.transpose() + r;
  const Eigen::Matrix<double, M, M> s_inv = s.inverse();
  const double d2 = (nu.transpose() * s_inv * nu)(0, 0);
  if (!(d2 <= gate)) return false;  // also rejects NaN
  const Eigen::Matrix<double, kStates, M> k = p_ * h.transpose() * s_inv;
  const Matrix ikh = Matrix::Identity() - k * h;
  p_ = ikh * p_ * ikh.transpose() + k * r * k.transpose();  // Joseph form: stays positive
  p_ = 0.5 * (p_ + p_.transpose());
  inject(k * nu);
  return true;
}

void Eskf::inject(const Vector& dx) noexcept {
  x_.east_m += dx(kPe);
  x_.north_m += dx(kPn);
  x_.v_east_mps += dx(kVe);
  x_.v_north_mps += dx(kVn);
  x_.heading_rad = wrap_two_pi(x_.heading_rad + dx(kPsi));
  x_.gyro_bias_radps += dx(kBg);
  x_.accel_bias_x_mps2 += dx(kBax);
  x_.accel_bias_y_mps2 += dx(kBay);
  if (params_.estimate_heading_bias) x_.heading_bias_rad = wrap_pi(x_.heading_bias_rad + dx(kBpsi));
}

void Eskf::fuse_fix(const GpsInput& fix, std::int64_t meas_ns) noexcept {
  if (!passes_quality(fix)) {
    ++counters_.gps_rejected_quality;
    good_fixes_ = 0;
    return;
  }
  if (!initialised_) {
    if (++good_fixes_ >= params_.good_fixes_required && have_imu_) initialise(fix, meas_ns);
    return;
  }
  const double sigma = position_sigma(fix);
  {
    Eigen::Matrix<double, 2, kStates> h = Eigen::Matrix<double, 2, kStates>::Zero();
    h(0, kPe) = 1;
    h(1, kPn) = 1;
    const Eigen::Vector2d nu(fix.east_m - x_.east_m, fix.north_m - x_.north_m);
    const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * sigma * sigma;
    if (update<2>(h, nu, r, params_.gate_pos_chi2)) {
      rejecting_since_ns_ = -1;
      last_fused_fix_ns_ = meas_ns;
    } else {
      ++counters_.pos_rejected;
      if (rejecting_since_ns_ < 0) {
        rejecting_since_ns_ = meas_ns;
      } else if (meas_ns - rejecting_since_ns_ >= to_ns(params_.reset_after_s)) {
        // The receiver has been consistently elsewhere: believe it (ArduPilot's glitch reset).
        reset_position(fix, sigma);
        ++counters_.resets;
        rejecting_since_ns_ = -1;
        last_fused_fix_ns_ = meas_ns;
      }
    }
  }
  {
    // Velocity: from speed and course; a receiver that reports no course and a speed near
    // zero is saying the car stands still.
    Eigen::Vector2d z;
    double sv = params_.gps_vel_sigma_mps;
    bool have = true;
    if (fix.course_rad) {
      z = {fix.speed_mps * std::sin(*fix.course_rad), fix.speed_mps * std::cos(*fix.course_rad)};
    } else if (fix.speed_mps <= 2.0 * params_.gps_vel_sigma_mps) {
      z = {0, 0};
      sv = std::max(sv, fix.speed_mps);
    } else {
      have = false;
    }
    if (have) {
      Eigen::Matrix<double, 2, kStates> h = Eigen::Matrix<double, 2, kStates>::Zero();
      h(0, kVe) = 1;
      h(1, kVn) = 1;
      const Eigen::Vector2d nu(z(0) - x_.v_east_mps, z(1) - x_.v_north_mps);
      const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * sv * sv;
      if (!update<2>(h, nu, r, params_.gate_vel_chi2)) ++counters_.vel_rejected;
    }
  }
  {
    // Lateral velocity of the antenna (rightwards): what the turn gives it, nothing more. This
    // is what makes the heading observable from GPS velocity while driving. In a steady turn
    // at yaw rate r the rear axle slides outwards by the rear tyres' slip, m v^2 r l_f /
    // (L C_r), and a point l_a ahead of it moves r l_a inwards: v_lat = r (l_a - k v^2). The
    // yaw rate is the gyro's at the fix's time; the steering feedback, reported at arrival,
    // is 0.1 s late, and the kinematic slip alone leaves the tyres' part (0.2 m/s at 7 m/s and
    // 0.7 rad/s on the simulated car) to bias the heading in every turn.
    const double sh = std::sin(x_.heading_rad), ch = std::cos(x_.heading_rad);
    const double v_fwd = sh * x_.v_east_mps + ch * x_.v_north_mps;
    if (v_fwd >= params_.min_course_speed_mps) {
      const double rate = heading_rate(last_processed_) - x_.gyro_bias_radps;
      const double lever_m =
          params_.antenna_from_rear_axle_m - params_.nhc_tyre_compliance_s2pm * v_fwd * v_fwd;
      const double v_lat = ch * x_.v_east_mps - sh * x_.v_north_mps;
      Eigen::Matrix<double, 1, kStates> h = Eigen::Matrix<double, 1, kStates>::Zero();
      h(0, kVe) = ch;
      h(0, kVn) = -sh;
      h(0, kPsi) = -v_fwd;
      h(0, kBg) = -lever_m;  // the predicted lateral velocity falls as the bias estimate rises
      const Eigen::Matrix<double, 1, 1> nu(rate * lever_m - v_lat);
      const Eigen::Matrix<double, 1, 1> r(params_.nhc_sigma_mps * params_.nhc_sigma_mps);
      (void)update<1>(h, nu, r, params_.gate_heading_chi2);
    }
  }
}

NavEstimate Eskf::estimate(std::int64_t now_ns) const noexcept {
  NavEstimate e;
  e.time_ns = now_ns;
  e.not_initialised = !initialised_;
  e.imu_stale = !have_imu_ || now_ns - newest_imu_ns_ > to_ns(params_.imu_stale_after_s);
  e.gps_stale = !initialised_ ||
                now_ns - (last_fused_fix_ns_ + latency_ns_) > to_ns(params_.gps_stale_after_s);
  if (!initialised_) return e;
  // Carry the horizon state to now through the samples the filter has not reached yet.
  Nominal y = x_;
  std::int64_t t = filter_ns_;
  const ImuInput* newest = &last_processed_;
  for (std::size_t i = 0; i < imu_count_; ++i) {
    const ImuInput& s = imu_[(imu_head_ + i) % kImuCapacity];
    if (s.time_ns > now_ns) break;
    const double dt = static_cast<double>(s.time_ns - t) * 1e-9;
    if (dt > 0 && dt <= params_.max_imu_dt_s) propagate(y, s, dt);
    if (dt > 0) t = s.time_ns;
    newest = &s;
  }
  const double tail = static_cast<double>(now_ns - t) * 1e-9;
  if (tail > 0 && tail <= params_.max_imu_dt_s) propagate(y, *newest, tail);
  e.east_m = y.east_m;
  e.north_m = y.north_m;
  e.v_east_mps = y.v_east_mps;
  e.v_north_mps = y.v_north_mps;
  e.speed_mps = std::hypot(y.v_east_mps, y.v_north_mps);
  e.heading_rad = y.heading_rad;
  e.yaw_rate_radps = heading_rate(*newest) - y.gyro_bias_radps;
  e.pos_sigma_m = std::sqrt(std::max(p_(kPe, kPe), p_(kPn, kPn)));
  e.vel_sigma_mps = std::sqrt(std::max(p_(kVe, kVe), p_(kVn, kVn)));
  e.heading_sigma_rad = std::sqrt(p_(kPsi, kPsi));
  e.gyro_bias_radps = y.gyro_bias_radps;
  e.heading_bias_rad = y.heading_bias_rad;
  return e;
}

}  // namespace fsae::estimation
