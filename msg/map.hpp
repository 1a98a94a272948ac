#pragma once
// A map in memory: the datum, the route and the fence posts, in local ENU metres at the datum.
// Fixed capacity and trivially copyable, because the loop receives a map by a copy into the
// inactive slot of a double buffer (design.md §4), never by pointers into heap storage. A
// contract between processes (the operator writes maps, control drives them), so it lives in
// msg/; control/map/ holds what is done with maps (files, building, editing, checks).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>

namespace fsae::msg {

// design.md §4: bounded maps. 4096 waypoints at the recording spacing of 5.5 m is 22 km of route.
inline constexpr std::size_t kMaxWaypoints = 4096;
inline constexpr std::size_t kMaxFencePosts = 1024;
inline constexpr std::size_t kMaxDetectedPosts = 1024;
// A point further than this from its datum is a typo or a wrong datum, not a track: LocalCartesian
// is a tangent plane, and at 20 km its curvature drop (31 m) is already far from a flat track.
inline constexpr double kMaxRangeFromDatum_m = 20'000.0;
// Per-waypoint speed limits above this are rejected (80 km/h top speed of the car, design.md §1).
inline constexpr double kMaxSpeedLimit_mps = 30.0;

struct Datum {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
};

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

struct EnuPoint {
  double east_m = 0.0;
  double north_m = 0.0;
};

struct Waypoint {
  EnuPoint pos;
  // 0 = no limit of its own; the curvature rule still applies.
  double speed_limit_mps = 0.0;
};

struct Map {
  static constexpr std::uint32_t kVersion = 1;  // bump on any layout change
  Datum datum;
  bool has_datum = false;
  // A lap map: the route continues from the last waypoint back to the first.
  bool closed = false;
  std::size_t waypoint_count = 0;
  std::size_t fence_count = 0;
  std::size_t detected_count = 0;
  std::array<Waypoint, kMaxWaypoints> waypoints{};
  std::array<EnuPoint, kMaxFencePosts> fence_posts{};
  // Posts seen by the lidar (`I` lines): kept for dumps and displays, never used to stop.
  std::array<EnuPoint, kMaxDetectedPosts> detected_posts{};

  [[nodiscard]] std::span<const Waypoint> route() const {
    return {waypoints.data(), waypoint_count};
  }
  [[nodiscard]] std::span<const EnuPoint> fences() const {
    return {fence_posts.data(), fence_count};
  }
  [[nodiscard]] std::span<const EnuPoint> detected() const {
    return {detected_posts.data(), detected_count};
  }
};
static_assert(std::is_trivially_copyable_v<Map>, "maps are published by copy into shared memory");

inline void clear(Map& m) {
  m.has_datum = false;
  m.closed = false;
  m.waypoint_count = 0;
  m.fence_count = 0;
  m.detected_count = 0;
}

}  // namespace fsae::msg
