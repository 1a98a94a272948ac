#pragma once
// Drive-to-record: the datum at the first position, then a waypoint every `spacing_m` of driven
// path, and fence posts dropped at the car's position on request. It allocates its map once, at
// construction. The *_rt calls are the loop's (car/cycle records from the fused position every
// cycle): noexcept, allocation-free, an error code instead of a message; the Status calls say
// the same in words, for host-side callers.

#include <cstdint>
#include <memory>
#include <optional>

#include "control/map/edge_sightings.hpp"
#include "control/map/geo.hpp"
#include "control/map/map_types.hpp"

namespace fsae::control::map {

struct RecorderConfig {
  // research/original-system.md §3.2: the original recorded a point every 2 x 2.75 m.
  double spacing_m;
  // A position further than this from the previous one is a GPS jump, not driving: it is
  // rejected, so one glitch cannot add a waypoint tens of metres off the road.
  double max_step_m;
};

enum class RecordError : std::uint8_t {
  none = 0,
  not_recording,
  bad_position,  // not a finite latitude/longitude in range
  bad_datum,     // start: altitude outside [-10000, 10000] m
  too_far,       // further than kMaxRangeFromDatum_m from the datum
  jump,          // further than max_step_m from the previous position: ignored
  map_full,      // kMaxWaypoints reached; recording continues, nothing is added
};
[[nodiscard]] const char* to_string(RecordError e) noexcept;

class MapRecorder {
 public:
  // How far from the start stop() looks for waypoints the lidar could not see ahead of the car
  // while recording: past the lidar's reach of about 20 m.
  static constexpr double kStartReach_m = 30.0;

  explicit MapRecorder(const RecorderConfig& config);

  // Clears the map, sets the datum here and records the first waypoint at it.
  [[nodiscard]] Status start(const GeoPoint& here, double alt_m = 0.0);
  // Accumulates driven distance and adds a waypoint once `spacing_m` has been driven since the
  // last one. Errors: not recording, bad position, jump, map full (recording continues; the
  // caller decides whether to stop).
  [[nodiscard]] Status update(const GeoPoint& here);
  [[nodiscard]] Status add_fence_post(const GeoPoint& here);
  // The same without messages, for the real-time loop.
  [[nodiscard]] RecordError start_rt(const GeoPoint& here, double alt_m = 0.0) noexcept;
  [[nodiscard]] RecordError update_rt(const GeoPoint& here) noexcept;
  // A road edge the lidar sees while recording (issue 17 item 2: the corridor of the map's
  // racing line): `distance_m` to the `side` of the car's path, `ahead_m` in front of the car at
  // `here` heading `heading_rad` (compass). It is kept by where it was seen (EdgeSightings), and
  // each waypoint gets the nearest sighting of each side within half the spacing, since the
  // lidar sees the road some 17-20 m ahead of the car; unseen: 0 (unknown). Ignored before
  // start and for a distance that is not in (0, kMaxEdgeDistance_m].
  void see_road_edge_rt(EdgeSide side, const GeoPoint& here, double heading_rad, double ahead_m,
                        double distance_m) noexcept;
  // Ends the recording; the map stays readable through map(). The first waypoints, which the
  // lidar could see only from behind the start, take what it saw of them as the recording
  // ended: on a lap, across its start.
  void stop() noexcept;

  [[nodiscard]] bool recording() const noexcept { return recording_; }
  [[nodiscard]] const Map& map() const noexcept { return *map_; }
  [[nodiscard]] std::uint64_t rejected_jumps() const { return rejected_jumps_; }

 private:
  [[nodiscard]] Status to_local(const GeoPoint& here, EnuPoint& out) const;
  [[nodiscard]] RecordError to_local_rt(const GeoPoint& here, EnuPoint& out) const noexcept;
  // Appends a waypoint at p with the edges seen there.
  void add_waypoint(const EnuPoint& p) noexcept;
  // Gives w's unknown sides the nearest sighting within half the spacing.
  void give_seen_edges(Waypoint& w) const noexcept;

  RecorderConfig config_;
  std::unique_ptr<Map> map_;
  std::optional<LocalFrame> frame_;
  bool recording_ = false;
  EnuPoint last_position_{};
  double driven_since_waypoint_m_ = 0.0;
  EdgeSightings edges_;
  double last_jump_m_ = 0.0;  // for the message
  std::uint64_t rejected_jumps_ = 0;
};

}  // namespace fsae::control::map
