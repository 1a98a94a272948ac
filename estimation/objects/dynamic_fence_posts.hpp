#pragma once
// IBEO objects as dynamic fence posts in the map (original-system.md §4.6, rebuilt): each
// object's contour points within max_range_m are taken from the lidar frame into the map frame
// with the fused pose (heading in radians and the lateral sign right, both wrong in the
// original), merged into an existing post within dedup_radius_m or added as a new one, and a
// post not seen for max_age_s is dropped. The original cleared and rebuilt its list every
// 0.4 s, so a post blinked out between rebuilds; here posts persist while seen. Bounded
// capacity: when full, the post seen longest ago gives way. Pure, allocation-free.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "config/params.hpp"
#include "config/vehicle_geometry.hpp"

namespace fsae::estimation {

struct ObjectParams {
  double max_range_m;
  double dedup_radius_m;
  double max_age_s;
  int min_hits;
  // From [vehicle] (config/vehicle_geometry.hpp), declared once there; car/cycle sets them.
  double lidar_forward_m = config::default_vehicle_geometry().lidar_from_antenna_x_m();
  double lidar_left_m = config::default_vehicle_geometry().lidar_from_antenna_y_m();
};

const config::Section<ObjectParams>& object_section();

// One point of an object's outline, lidar frame (x forward, y left), metres.
struct ObjectPoint {
  float x_m = 0, y_m = 0;
  std::uint16_t object_id = 0;
};

struct Pose2 {
  double east_m = 0, north_m = 0;
  double heading_rad = 0;  // compass
};

struct FencePost {
  double east_m = 0, north_m = 0;
  std::int64_t first_seen_ns = 0;
  std::int64_t last_seen_ns = 0;
  std::uint32_t hits = 0;
  std::uint16_t object_id = 0;
};

class DynamicFencePosts {
 public:
  static constexpr std::size_t kCapacity = 256;

  explicit DynamicFencePosts(const ObjectParams& params) : params_(params) {}

  // One object list, taken with the vehicle at `pose` (the reference point the lidar offsets
  // are measured from). Returns the number of posts added.
  std::size_t on_objects(std::int64_t now_ns, const Pose2& pose,
                         std::span<const ObjectPoint> points) noexcept;
  // Drops posts older than max_age_s; call it every cycle (on_objects calls it too).
  void age_out(std::int64_t now_ns) noexcept;

  // Posts seen at least min_hits times: what supervision treats as obstacles.
  [[nodiscard]] std::size_t confirmed(std::span<FencePost> out) const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return count_; }

 private:
  ObjectParams params_;
  std::array<FencePost, kCapacity> posts_{};
  std::size_t count_ = 0;
};

}  // namespace fsae::estimation
