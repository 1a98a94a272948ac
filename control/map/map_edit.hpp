#pragma once
// Map edits as commands (from the web editor or the operator link), each validated before it
// touches the map: an invalid command leaves the map exactly as it was and says why.

#include <cstddef>
#include <variant>

#include "control/map/map_types.hpp"

namespace fsae::control::map {

namespace edit {
// Inserts before `index` (index == count appends).
struct InsertWaypoint {
  std::size_t index;
  GeoPoint at;
  double speed_limit_mps;  // 0 = none
};
struct MoveWaypoint {
  std::size_t index;
  GeoPoint to;
};
struct DeleteWaypoint {
  std::size_t index;
};
struct SetSpeedLimit {
  std::size_t index;
  double speed_limit_mps;  // 0 = none
};
struct InsertFencePost {
  GeoPoint at;
};
struct MoveFencePost {
  std::size_t index;
  GeoPoint to;
};
struct DeleteFencePost {
  std::size_t index;
};
// Moves the datum; every point keeps its place on the ground (the original cleared the map).
struct SetDatum {
  Datum datum;
};
struct SetClosed {
  bool closed;
};
}  // namespace edit

using MapEdit = std::variant<edit::InsertWaypoint, edit::MoveWaypoint, edit::DeleteWaypoint,
                             edit::SetSpeedLimit, edit::InsertFencePost, edit::MoveFencePost,
                             edit::DeleteFencePost, edit::SetDatum, edit::SetClosed>;

[[nodiscard]] Status apply_edit(Map& m, const MapEdit& command);

}  // namespace fsae::control::map
