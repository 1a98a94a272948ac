#include "estimation/eskf/eskf_params.hpp"

#include <stdexcept>
#include <string>

namespace fsae::estimation {

const config::Section<EskfParams>& eskf_section() {
  using P = EskfParams;
  static const config::Section<P> section{
      "estimation.eskf",
      {
          // MTK receivers report a fix about 0.1 s after its epoch (ArduPilot's notes put u-blox
          // at 120-200 ms; research/estimation-control.md §1.3).
          config::real("gps_latency_s", &P::gps_latency_s, "s", 0.0, 1.0, 0.1,
                       "Age of a GPS fix when its last byte arrives"),
          config::real("horizon_delay_s", &P::horizon_delay_s, "s", 0.0, 1.0, 0.15,
                       "The filter runs this far behind now, so late fixes fuse at their time"),
          config::real("accel_noise_mps2", &P::accel_noise_mps2, "m/s^2", 1e-4, 10.0, 0.2,
                       "Accelerometer white noise plus unmodelled vibration"),
          // A legacy MTi's datasheet gyro noise, 0.05 deg/s/sqrt(Hz) = 0.00087 (the simulated
          // IMU's too), rounded up. 0.004 overstated it: measured on the simulator
          // (2026-12-14), the heading RMS moving and at standstill 0.39 and 0.66 deg against
          // 0.40 and 1.01 deg.
          config::real("gyro_noise_radps", &P::gyro_noise_radps, "rad/s/sqrt(Hz)", 1e-6, 1.0, 0.001,
                       "Gyro white noise density"),
          config::real("gyro_bias_rw", &P::gyro_bias_rw, "rad/s/sqrt(s)", 1e-8, 0.1, 2e-4,
                       "Gyro bias random walk"),
          config::real("accel_bias_rw", &P::accel_bias_rw, "m/s^2/sqrt(s)", 1e-8, 1.0, 2e-3,
                       "Accelerometer bias random walk"),
          config::flag("estimate_heading_bias", &P::estimate_heading_bias, true,
                       "Estimate the IMU's magnetic heading error (wander under disturbance)"),
          config::real("heading_bias_rw_deg", &P::heading_bias_rw_deg, "deg/sqrt(s)", 1e-6, 10.0,
                       0.03, "Random walk of the magnetic heading error"),
          // The paper measured 2.6° of mean deviation, but that error wanders over tens of
          // seconds: fused five times a second at its marginal sigma, the same error would be
          // counted many times over. Measured on the simulator (fsae-bench-estimation): 6° gives
          // 0.9° RMS moving and 1.4° at standstill, 2.6° gives 1.2° and 2.9°.
          config::real("imu_heading_sigma_deg", &P::imu_heading_sigma_deg, "deg", 0.01, 90.0, 6.0,
                       "IMU heading noise about its bias, allowing for its correlation"),
          config::real("imu_heading_interval_s", &P::imu_heading_interval_s, "s", 0.0, 10.0, 0.2,
                       "Fuse the IMU heading at most this often (its errors are correlated)"),
          config::real("gps_vel_sigma_mps", &P::gps_vel_sigma_mps, "m/s", 0.001, 10.0, 0.1,
                       "GPS velocity noise per axis"),
          // A consumer fix's error is mostly a bias correlated over minutes (the paper: 1.5 m
          // mean deviation over 40 minutes), which no filter can remove. Believing each fix to
          // its marginal ~1.5 m makes the estimate follow that wander at 5 Hz; a large sigma
          // leaves the short term to the IMU and the GPS velocity, and the bias is followed only
          // slowly. Measured on the simulator: 10 m per HDOP halves the high-frequency error of
          // 1.5 m per HDOP (0.115 m against 0.21 m RMS) at the same total error.
          config::real("gps_uere_m", &P::gps_uere_m, "m", 0.01, 50.0, 10.0,
                       "Position sigma per unit HDOP when the receiver sends no GST"),
          config::real("gps_pos_sigma_floor_m", &P::gps_pos_sigma_floor_m, "m", 0.001, 50.0, 0.3,
                       "Smallest position sigma believed for a non-RTK fix"),
          config::real("rtk_pos_sigma_m", &P::rtk_pos_sigma_m, "m", 0.001, 5.0, 0.02,
                       "Position sigma of an RTK fixed solution (fix quality 4) without GST"),
          config::real("nhc_sigma_mps", &P::nhc_sigma_mps, "m/s", 0.001, 10.0, 0.15,
                       "Lateral-velocity constraint: sideslip beyond the kinematic slip"),
          // k = m l_f / (L C_r): the simulated car's 325 kg, CG 0.86 m behind the front axle,
          // 1.6 m wheelbase and 26 kN/rad rear cornering stiffness (sim/vehicle/
          // vehicle_params.cpp) give 0.0067 s^2/m. On the real car: from the steering angle
          // against lateral acceleration on a steady circle.
          config::real("nhc_tyre_compliance_s2pm", &P::nhc_tyre_compliance_s2pm, "s^2/m", 0.0, 0.1,
                       0.0067,
                       "Rear tyres' slip per lateral acceleration, m l_f / (L C_r), for the "
                       "lateral-velocity constraint"),
          // Chi-square at 99.9 %: 13.8 for 2 degrees of freedom, 10.8 for 1.
          config::real("gate_pos_chi2", &P::gate_pos_chi2, "", 1.0, 1000.0, 13.8,
                       "Innovation gate of a GPS position (2 dof)"),
          config::real("gate_vel_chi2", &P::gate_vel_chi2, "", 1.0, 1000.0, 13.8,
                       "Innovation gate of a GPS velocity (2 dof)"),
          config::real("gate_heading_chi2", &P::gate_heading_chi2, "", 1.0, 1000.0, 10.8,
                       "Innovation gate of an IMU heading (1 dof)"),
          config::real("reset_after_s", &P::reset_after_s, "s", 0.1, 60.0, 5.0,
                       "GPS positions rejected this long reset the position to GPS"),
          // PX4's EKF2_GPS_CHECK asks for 6 satellites and an accuracy; a consumer MTK reports
          // HDOP only, so satellites and HDOP are what we can check.
          config::integer("min_sats", &P::min_sats, "", 0, 32, 5,
                          "Satellites a fix needs to be used"),
          config::real("max_hdop", &P::max_hdop, "", 0.5, 99.0, 5.0,
                       "Largest HDOP of a usable fix"),
          config::integer("good_fixes_required", &P::good_fixes_required, "", 1, 100, 5,
                          "Consecutive good fixes before the GPS is first used"),
          config::real("gps_stale_after_s", &P::gps_stale_after_s, "s", 0.05, 60.0, 1.0,
                       "No fused fix for this long: the position is dead reckoning (stale)"),
          config::real("imu_stale_after_s", &P::imu_stale_after_s, "s", 0.005, 10.0, 0.1,
                       "No IMU sample for this long: the estimate is stale"),
          config::real("max_imu_dt_s", &P::max_imu_dt_s, "s", 0.001, 1.0, 0.1,
                       "A longer gap between IMU samples is not integrated across"),
          config::real("min_course_speed_mps", &P::min_course_speed_mps, "m/s", 0.0, 10.0, 0.5,
                       "Below this speed the lateral-velocity constraint is not applied"),
          // The initial uncertainties (1 sigma) of what the first fix does not measure; the
          // position's is the fix's own sigma, an unknown heading's a full turn (pi).
          // Standing or slower than min_course_speed_mps the velocity is taken as zero: 1 m/s
          // covers a car creeping at twice that speed when the filter starts.
          config::real("init_vel_sigma_mps", &P::init_vel_sigma_mps, "m/s", 0.01, 20.0, 1.0,
                       "Initial velocity sigma when the first fix gives no usable course"),
          // The course of a fix just over min_course_speed_mps: the GPS velocity noise
          // (gps_vel_sigma_mps, 0.1 m/s) across 0.5 m/s is atan(0.1 / 0.5) = 11 deg.
          config::real("init_course_heading_sigma_deg", &P::init_course_heading_sigma_deg, "deg",
                       0.1, 180.0, 10.0,
                       "Initial heading sigma when the heading comes from the GPS course"),
          // The IMU's magnetic heading error near the car's motors and steel: the paper measured
          // 2.6 deg of mean deviation (see imu_heading_sigma_deg), 5 deg covers it at ~2 sigma.
          config::real("init_heading_bias_sigma_deg", &P::init_heading_bias_sigma_deg, "deg", 0.1,
                       90.0, 5.0,
                       "Initial sigma of the IMU's magnetic heading error (estimate_heading_bias)"),
          // 0.01 rad/s = 0.57 deg/s: a MEMS gyro's turn-on bias is a fraction of a deg/s; at
          // standstill the heading holds while the filter learns it.
          config::real("init_gyro_bias_sigma_radps", &P::init_gyro_bias_sigma_radps, "rad/s", 1e-5,
                       1.0, 0.01, "Initial gyro (yaw axis) bias sigma"),
          // A 1 deg levelling error alone puts g sin(1 deg) = 0.17 m/s^2 into a horizontal
          // axis; 0.2 covers it with a MEMS accelerometer's own offset.
          config::real("init_accel_bias_sigma_mps2", &P::init_accel_bias_sigma_mps2, "m/s^2", 1e-4,
                       5.0, 0.2, "Initial accelerometer bias sigma per body axis (x, y)"),
      }};
  return section;
}

void check_eskf_params(const EskfParams& params) {
  if (params.horizon_delay_s < params.gps_latency_s) {
    throw std::invalid_argument(
        "estimation.eskf.horizon_delay_s = " + std::to_string(params.horizon_delay_s) +
        " must be at least estimation.eskf.gps_latency_s = " +
        std::to_string(params.gps_latency_s));
  }
  if (params.antenna_from_rear_axle_m > params.wheelbase_m) {
    throw std::invalid_argument(
        "the GPS antenna is beyond the front axle (vehicle.antenna_x_m, vehicle.wheelbase_m)");
  }
}

}  // namespace fsae::estimation
