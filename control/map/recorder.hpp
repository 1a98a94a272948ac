#pragma once
// Drive-to-record: the datum at the first position, then a waypoint every `spacing_m` of driven
// path, and fence posts dropped at the car's position on request. It allocates its map once, at
// construction. The *_rt calls are the loop's (car/cycle records from the fused position every
// cycle): noexcept, allocation-free, an error code instead of a message; the Status calls say
// the same in words, for host-side callers.

#include <cstdint>
#include <memory>
#include <optional>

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
  // The road edges the lidar sees beside the car now (estimation's road_edges: distance to the
  // left and right edge; negative, zero, non-finite or beyond kMaxEdgeDistance_m: not seen),
  // stored on every waypoint recorded until the next call, so a recorded map carries the edges
  // its racing line needs (issue 17 item 5). Not wired from car/cycle yet.
  void set_road_edges_rt(double left_edge_m, double right_edge_m) noexcept;
  // Ends the recording; the map stays readable through map().
  void stop() noexcept;

  [[nodiscard]] bool recording() const noexcept { return recording_; }
  [[nodiscard]] const Map& map() const noexcept { return *map_; }
  [[nodiscard]] std::uint64_t rejected_jumps() const { return rejected_jumps_; }

 private:
  [[nodiscard]] Status to_local(const GeoPoint& here, EnuPoint& out) const;
  [[nodiscard]] RecordError to_local_rt(const GeoPoint& here, EnuPoint& out) const noexcept;

  RecorderConfig config_;
  std::unique_ptr<Map> map_;
  std::optional<LocalFrame> frame_;
  bool recording_ = false;
  EnuPoint last_position_{};
  double driven_since_waypoint_m_ = 0.0;
  double left_edge_m_ = 0.0;  // 0: unknown
  double right_edge_m_ = 0.0;
  double last_jump_m_ = 0.0;  // for the message
  std::uint64_t rejected_jumps_ = 0;
};

}  // namespace fsae::control::map
