#include "car/adapt/control_input.hpp"

namespace fsae::car::adapt {

control::Estimate to_control_estimate(const estimation::NavEstimate& e, const MapFrames& frames,
                                      const control::map::EnuPoint& landmark_offset,
                                      std::int64_t now_ns) {
  control::Estimate out;
  out.stamp_ns = now_ns;  // estimate(now) carries the filter to now
  out.position = frames.to_map(e.east_m, e.north_m);
  out.position.east_m += landmark_offset.east_m;
  out.position.north_m += landmark_offset.north_m;
  out.heading_rad = e.heading_rad;
  out.speed_mps = e.speed_mps;
  out.yaw_rate_radps = e.yaw_rate_radps;
  out.stale = e.stale();
  return out;
}

control::Estimate to_control_estimate(const estimation::NavEstimate& e,
                                      std::int64_t now_ns) noexcept {
  control::Estimate out;
  out.stamp_ns = now_ns;
  out.position = {e.east_m, e.north_m};
  out.heading_rad = e.heading_rad;
  out.speed_mps = e.speed_mps;
  out.yaw_rate_radps = e.yaw_rate_radps;
  out.stale = e.stale();
  return out;
}

control::supervision::SensorHealth to_sensor_health(const estimation::NavEstimate& e,
                                                    bool lowlevel_stale) noexcept {
  return {e.gps_stale, e.imu_stale, lowlevel_stale};
}

}  // namespace fsae::car::adapt
