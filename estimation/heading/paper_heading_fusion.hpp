#pragma once
// The paper's heading fusion (§3.2), rebuilt without the original's mistakes (original-system.md
// §4.1: a fixed linear 2-5 m/s blend on the previous fused speed, a steering term added to the
// IMU heading in degrees, no wrap, a detached thread sleeping 100 ms for the interpolation):
// - at each GPS fix the course, corrected to a heading for the antenna's kinematic slip angle
//   in turns, and the IMU heading are blended with the speed-dependent weight table, zero GPS
//   weight below gps_min_speed_mps and whenever the fix has no course;
// - between fixes the fused heading follows the IMU's heading change since that fix.
// Pure and allocation-free; time passed in. Headings are compass radians (angles.hpp).

#include <cstdint>
#include <optional>

#include "estimation/heading/heading_params.hpp"

namespace fsae::estimation {

struct HeadingEstimate {
  std::int64_t time_ns = 0;
  double heading_rad = 0;  // compass, [0, 2 pi)
  double sigma_rad = 0;    // 1-sigma, from the blend's combined variance (paper eq. 2)
  double gps_weight = 0;   // the weight the GPS course got at the last fix
  bool stale = true;       // no IMU heading within stale_after_ns (or none yet)
};

struct GpsCourseInput {
  std::int64_t time_ns = 0;
  std::optional<double> course_rad;  // the NMEA track; empty at standstill
  double speed_mps = 0;
  double steer_rad = 0;  // front wheel angle, clockwise (right) positive
};

class PaperHeadingFusion {
 public:
  explicit PaperHeadingFusion(const HeadingConfig& config) : config_(config) {}

  // The IMU's (magnetic) heading: every sample, before or between fixes.
  HeadingEstimate on_imu_heading(std::int64_t now_ns, double imu_heading_rad) noexcept;
  // A GPS fix, blended with the latest IMU heading. Without any IMU heading yet the GPS heading
  // is taken as it is (if there is one).
  HeadingEstimate on_gps(const GpsCourseInput& fix) noexcept;
  // The estimate at now_ns, with its stale flag brought up to date.
  [[nodiscard]] HeadingEstimate estimate(std::int64_t now_ns) const noexcept;

  // The heading the antenna's course implies: course minus the antenna's slip angle
  // atan(l_a tan(δ) / L) of a kinematic bicycle (the antenna l_a ahead of the rear axle).
  [[nodiscard]] double heading_from_course(double course_rad, double steer_rad) const noexcept;

 private:
  HeadingConfig config_;
  bool have_imu_ = false;
  bool have_fix_ = false;
  std::int64_t last_imu_ns_ = 0;
  double imu_now_rad_ = 0;
  double imu_at_fix_rad_ = 0;
  double fused_at_fix_rad_ = 0;
  double sigma_at_fix_rad_ = 0;
  double gps_weight_ = 0;
};

}  // namespace fsae::estimation
