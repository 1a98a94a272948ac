#include "car/adapt/sensor_inputs.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "estimation/angles.hpp"

namespace fsae::car::adapt {

using estimation::ImuInput;
using estimation::kPi;
using estimation::LidarScanPoint;
using estimation::ObjectPoint;
using estimation::wrap_two_pi;
namespace {

using Mat = std::array<double, 9>;

// R_ENU,L for the device's local frame.
Mat enu_from_local(drivers::xsens::CoordinateFrame frame) {
  using F = drivers::xsens::CoordinateFrame;
  switch (frame) {
    case F::ned:  // N E D -> E N U
      return {0, 1, 0, 1, 0, 0, 0, 0, -1};
    case F::nwu:  // N W U -> E N U: east = -west, north = north
      return {0, -1, 0, 1, 0, 0, 0, 0, 1};
    default:
      return {1, 0, 0, 0, 1, 0, 0, 0, 1};
  }
}

Mat mul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      for (int col = 0; col < 3; ++col) c[3 * r + col] += a[3 * r + k] * b[3 * k + col];
    }
  }
  return c;
}

}  // namespace

bool to_imu_input(const drivers::xsens::XsensData& data, ImuInput& out) noexcept {
  if (!data.present.rotation || !data.present.gyro || !data.present.accel) return false;
  const Mat r = mul(enu_from_local(data.frame), data.R_LS);  // R_ENU,S, S = FLU
  out.time_ns = data.rx_time_ns;
  // ENU yaw of the forward axis (from east, anticlockwise) to a compass heading.
  out.heading_rad = wrap_two_pi(kPi / 2 - std::atan2(r[3], r[0]));
  out.pitch_rad = -std::asin(std::clamp(r[6], -1.0, 1.0));  // nose up positive
  out.roll_rad = std::atan2(r[7], r[8]);                    // right side down positive
  out.gyro_radps[0] = data.gyro_radps[0];
  out.gyro_radps[1] = -data.gyro_radps[1];
  out.gyro_radps[2] = -data.gyro_radps[2];
  out.accel_mps2[0] = data.accel_mps2[0];
  out.accel_mps2[1] = -data.accel_mps2[1];
  out.accel_mps2[2] = -data.accel_mps2[2];
  return true;
}

std::size_t to_lidar_points(const drivers::ibeo::IbeoScan& scan,
                            const drivers::ibeo::LayerTable& layers,
                            std::span<LidarScanPoint> out) noexcept {
  std::size_t n = 0;
  const std::size_t count = std::min<std::size_t>(scan.point_count, scan.points.size());
  for (std::size_t i = 0; i < count && n < out.size(); ++i) {
    const drivers::ibeo::IbeoScanPoint& p = scan.points[i];
    drivers::ibeo::LidarPoint xyz;
    if (!drivers::ibeo::to_lidar_xyz(p, layers, xyz)) continue;
    out[n++] = {xyz.x_m, xyz.y_m, xyz.z_m, p.layer, p.echo};
  }
  return n;
}

std::size_t to_object_points(const drivers::ibeo::IbeoObjectList& objects,
                             std::span<ObjectPoint> out) noexcept {
  std::size_t n = 0;
  const std::size_t count = std::min<std::size_t>(objects.object_count, objects.objects.size());
  for (std::size_t i = 0; i < count; ++i) {
    const drivers::ibeo::IbeoObject& o = objects.objects[i];
    const std::size_t k = std::min<std::size_t>(o.contour_count, o.contour.size());
    for (std::size_t j = 0; j < k && n < out.size(); ++j) {
      out[n++] = {o.contour[j].x_m, o.contour[j].y_m, o.id};
    }
  }
  return n;
}

}  // namespace fsae::car::adapt
