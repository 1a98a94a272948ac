#pragma once
// Checked additions to a Map, shared by the file readers, the recorder and the edit commands,
// so every way into a map enforces the same bounds. Errors carry no location; callers add it.

#include "control/map/geo.hpp"
#include "control/map/map_types.hpp"

namespace fsae::control::map {

enum class PointKind { waypoint, fence_post, detected_post, racing_line_point };

[[nodiscard]] const char* point_kind_name(PointKind kind);

// Checks a datum (finite, in range) and sets it; the map's points are not touched.
[[nodiscard]] Status check_datum(const Datum& datum);

// Checks range from the datum and capacity, then appends.
[[nodiscard]] Status append_point(Map& m, PointKind kind, const EnuPoint& p);
// Checks the speed limit (0 = none, else (0, kMaxSpeedLimit_mps]) and the point, then appends.
[[nodiscard]] Status append_waypoint(Map& m, const EnuPoint& p, double speed_limit_mps);

// Checks the edge distances (each 0 = unknown, else (0, kMaxEdgeDistance_m]) and sets them on
// waypoint `index` (which must exist).
[[nodiscard]] Status set_waypoint_edges(Map& m, std::size_t index, double left_edge_m,
                                        double right_edge_m);

[[nodiscard]] Status check_point(const EnuPoint& p);
[[nodiscard]] Status check_edges(double left_edge_m, double right_edge_m);
[[nodiscard]] Status check_speed_limit(double speed_limit_mps);

}  // namespace fsae::control::map
