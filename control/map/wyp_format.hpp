#pragma once
// The `.wyp` map text format of the original car (research/original-system.md §3.1), read and
// written, and our version 2 of it.
//
// One record per line, comma-separated; blank lines, `#` comments (whole line or trailing) and
// surrounding spaces are ignored. The record type is the first character of the first field:
//   V,<n>                       version header, optional, before any other record
//   D,<lat>,<lon>[,<alt_m>]     datum, exactly once, before any point
//   C,<0|1>                     closed (lap) map, version 2 and 3
//   <n>,<a>,<b>[,<speed_mps>[,<left_edge_m>,<right_edge_m>]]
//                               waypoint; n is written but ignored on load (line order is route
//                               order); the speed limit (0 = none) is optional, the road edges
//                               (distance to the left and right edge, 0 = unknown) version 3 only
//   F<n>,<a>,<b>                fence post
//   I<n>,<a>,<b>                lidar-detected post (in dumps)
//   R<n>,<a>,<b>                racing line point, in order, version 3 only
// Version 1 (the original; also a file with no V line): a, b are x east and y north metres from
// the datum in the original's flat projection, converted back through its exact inverse.
// Version 2: a, b are latitude and longitude in degrees. Version 3: as version 2, with road
// edges on the waypoints and the racing line (control/racing/map_line.hpp).

#include <string>
#include <string_view>

#include "control/map/map_types.hpp"

namespace fsae::control::map {

enum class WypVersion { v1_legacy = 1, v2 = 2, v3 = 3 };

// Replaces `out` with the map in `text`. On error `out` is unspecified and the message reads
// "<source>:<line>: <what is wrong>".
[[nodiscard]] Status parse_wyp(std::string_view text, std::string_view source, Map& out);

// Version 2 and 3 keep everything: asked for version 2, a map with road edges or a racing line is
// written as version 3 (the lowest that carries them, so maps without stay readable by builds
// that know only version 2). Version 1 is for the original's tools: no header, no comments,
// x/y in its projection; it cannot carry speed limits, the closed flag, edges or a line, so it
// refuses a map that has them rather than drop them silently.
[[nodiscard]] Status format_wyp(const Map& m, WypVersion version, std::string& out);

}  // namespace fsae::control::map
