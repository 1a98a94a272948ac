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
// A road edge further than this from its waypoint is a typo: the widest FSAE test ground (a car
// park) is about 100 m across, and the corridor of a racing line is a few metres.
inline constexpr double kMaxEdgeDistance_m = 50.0;
// The racing line (control/racing/map_line.hpp) is resampled at about the waypoints' spacing,
// so it needs no more points than they do.
inline constexpr std::size_t kMaxRacingLinePoints = kMaxWaypoints;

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
  // Distance from the waypoint to the road's left and right edge, square to the route, for the
  // segment that starts here (0 = unknown). The racing line is placed inside them.
  double left_edge_m = 0.0;
  double right_edge_m = 0.0;
};

struct Map {
  // 2: waypoint edges and the racing line (issue 17 item 2).
  static constexpr std::uint32_t kVersion = 2;  // bump on any layout change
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
  // The line the car drives when the map has one (computed from the edges, never recorded); 0
  // points: the waypoints themselves are the line.
  std::size_t racing_line_count = 0;
  std::array<EnuPoint, kMaxRacingLinePoints> racing_line_points{};

  [[nodiscard]] std::span<const Waypoint> route() const {
    return {waypoints.data(), waypoint_count};
  }
  [[nodiscard]] std::span<const EnuPoint> fences() const {
    return {fence_posts.data(), fence_count};
  }
  [[nodiscard]] std::span<const EnuPoint> detected() const {
    return {detected_posts.data(), detected_count};
  }
  [[nodiscard]] std::span<const EnuPoint> racing_line() const {
    return {racing_line_points.data(), racing_line_count};
  }
  // True when any waypoint carries an edge distance.
  [[nodiscard]] bool has_edges() const {
    for (const auto& w : route()) {
      if (w.left_edge_m > 0.0 || w.right_edge_m > 0.0) return true;
    }
    return false;
  }
};
static_assert(std::is_trivially_copyable_v<Map>, "maps are published by copy into shared memory");

inline void clear(Map& m) {
  m.has_datum = false;
  m.closed = false;
  m.waypoint_count = 0;
  m.fence_count = 0;
  m.detected_count = 0;
  m.racing_line_count = 0;
}

}  // namespace fsae::msg
