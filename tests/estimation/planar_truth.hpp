#pragma once
// A car's true planar motion, written in closed form for the filter tests: standing still at
// the origin facing north, accelerating to cruise speed, cruising north, then turning right on a
// circle for ever. IMU samples and GPS fixes are made from it with seeded noise.

#include <cmath>
#include <cstdint>
#include <random>

#include "estimation/angles.hpp"
#include "estimation/eskf/eskf_types.hpp"

namespace fsae::estimation::test {

inline constexpr double kGravity = 9.80665;

struct Truth {
  double east_m = 0, north_m = 0, speed_mps = 0, heading_rad = 0, yaw_rate_radps = 0;
  double a_fwd_mps2 = 0, a_right_mps2 = 0;
};

struct PlanarTruth {
  double rest_s = 2;      // standstill
  double accel_mps2 = 2;  // then this until cruise
  double cruise_mps = 10;
  double turn_at_s = 20;  // the right turn starts here
  double turn_radius_m = 40;

  [[nodiscard]] Truth at(double t) const {
    Truth x;
    const double t_acc = cruise_mps / accel_mps2;
    const double north_after_acc = 0.5 * accel_mps2 * t_acc * t_acc;
    if (t < rest_s) return x;
    if (t < rest_s + t_acc) {
      const double tau = t - rest_s;
      x.speed_mps = accel_mps2 * tau;
      x.north_m = 0.5 * accel_mps2 * tau * tau;
      x.a_fwd_mps2 = accel_mps2;
      return x;
    }
    const double north_at_turn = north_after_acc + cruise_mps * (turn_at_s - rest_s - t_acc);
    x.speed_mps = cruise_mps;
    if (t < turn_at_s) {
      x.north_m = north_after_acc + cruise_mps * (t - rest_s - t_acc);
      return x;
    }
    const double w = cruise_mps / turn_radius_m;  // clockwise
    const double psi = w * (t - turn_at_s);
    x.heading_rad = wrap_two_pi(psi);
    x.yaw_rate_radps = w;
    x.a_right_mps2 = cruise_mps * w;  // centripetal, towards the centre on the right
    x.east_m = turn_radius_m - turn_radius_m * std::cos(psi);
    x.north_m = north_at_turn + turn_radius_m * std::sin(psi);
    return x;
  }
};

struct SensorNoise {
  double gps_pos_sigma_m = 1.0;
  double gps_vel_sigma_mps = 0.1;
  double gps_latency_s = 0.1;
  double gyro_sigma_radps = 0.003;
  double gyro_bias_radps = 0.004;
  double accel_sigma_mps2 = 0.05;
  double imu_heading_bias_rad = 3.0 * kDegToRad;  // a magnetic disturbance
  double imu_heading_sigma_rad = 1.0 * kDegToRad;
};

class SensorModel {
 public:
  SensorModel(PlanarTruth truth, SensorNoise noise, unsigned seed)
      : truth_(truth), noise_(noise), rng_(seed) {}

  ImuInput imu(std::int64_t t_ns) {
    const Truth x = truth_.at(static_cast<double>(t_ns) * 1e-9);
    ImuInput s;
    s.time_ns = t_ns;
    s.gyro_radps[2] = x.yaw_rate_radps + noise_.gyro_bias_radps + n(noise_.gyro_sigma_radps);
    s.accel_mps2[0] = x.a_fwd_mps2 + n(noise_.accel_sigma_mps2);
    s.accel_mps2[1] = x.a_right_mps2 + n(noise_.accel_sigma_mps2);
    s.accel_mps2[2] = -kGravity + n(noise_.accel_sigma_mps2);
    s.heading_rad =
        wrap_two_pi(x.heading_rad + noise_.imu_heading_bias_rad + n(noise_.imu_heading_sigma_rad));
    return s;
  }

  // The fix of epoch meas_ns, arriving gps_latency_s later.
  GpsInput gps(std::int64_t meas_ns, double offset_east_m = 0) {
    const Truth x = truth_.at(static_cast<double>(meas_ns) * 1e-9);
    GpsInput f;
    f.rx_time_ns = meas_ns + static_cast<std::int64_t>(noise_.gps_latency_s * 1e9);
    f.east_m = x.east_m + offset_east_m + n(noise_.gps_pos_sigma_m);
    f.north_m = x.north_m + n(noise_.gps_pos_sigma_m);
    const double ve = x.speed_mps * std::sin(x.heading_rad) + n(noise_.gps_vel_sigma_mps);
    const double vn = x.speed_mps * std::cos(x.heading_rad) + n(noise_.gps_vel_sigma_mps);
    f.speed_mps = std::hypot(ve, vn);
    if (f.speed_mps > 0.3) f.course_rad = wrap_two_pi(std::atan2(ve, vn));
    f.fix_quality = 1;
    f.num_sats = 9;
    f.hdop = 0.9;
    f.pos_sigma_m = noise_.gps_pos_sigma_m;
    return f;
  }

  [[nodiscard]] const PlanarTruth& truth() const { return truth_; }

 private:
  double n(double sigma) {
    return sigma > 0 ? std::normal_distribution<double>(0, sigma)(rng_) : 0;
  }

  PlanarTruth truth_;
  SensorNoise noise_;
  std::mt19937_64 rng_;
};

}  // namespace fsae::estimation::test
