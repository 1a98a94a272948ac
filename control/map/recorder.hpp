#pragma once
// Drive-to-record: the datum at the first position, then a waypoint every `spacing_m` of driven
// path, and fence posts dropped at the car's position on request. Host side (the operator
// process feeds it positions); it allocates its map once, at construction.

#include <cstdint>
#include <memory>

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
  // Ends the recording; the map stays readable through map().
  void stop();

  [[nodiscard]] bool recording() const { return recording_; }
  [[nodiscard]] const Map& map() const { return *map_; }
  [[nodiscard]] std::uint64_t rejected_jumps() const { return rejected_jumps_; }

 private:
  [[nodiscard]] Status to_local(const GeoPoint& here, EnuPoint& out) const;

  RecorderConfig config_;
  std::unique_ptr<Map> map_;
  std::unique_ptr<LocalFrame> frame_;
  bool recording_ = false;
  EnuPoint last_position_{};
  double driven_since_waypoint_m_ = 0.0;
  std::uint64_t rejected_jumps_ = 0;
};

}  // namespace fsae::control::map
