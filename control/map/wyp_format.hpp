#pragma once
// The `.wyp` map text format of the original car (research/original-system.md §3.1), read and
// written, and our version 2 of it.
//
// One record per line, comma-separated; blank lines, `#` comments (whole line or trailing) and
// surrounding spaces are ignored. The record type is the first character of the first field:
//   V,<n>                       version header, optional, before any other record
//   D,<lat>,<lon>[,<alt_m>]     datum, exactly once, before any point
//   C,<0|1>                     closed (lap) map, version 2 only
//   <n>,<a>,<b>[,<speed_mps>]   waypoint; n is written but ignored on load (line order is route
//                               order); the speed limit is optional
//   F<n>,<a>,<b>                fence post
//   I<n>,<a>,<b>                lidar-detected post (in dumps)
// Version 1 (the original; also a file with no V line): a, b are x east and y north metres from
// the datum in the original's flat projection, converted back through its exact inverse.
// Version 2: a, b are latitude and longitude in degrees.

#include <string>
#include <string_view>

#include "control/map/map_types.hpp"

namespace fsae::control::map {

enum class WypVersion { v1_legacy = 1, v2 = 2 };

// Replaces `out` with the map in `text`. On error `out` is unspecified and the message reads
// "<source>:<line>: <what is wrong>".
[[nodiscard]] Status parse_wyp(std::string_view text, std::string_view source, Map& out);

// Version 2 keeps everything. Version 1 is for the original's tools: no header, no comments,
// x/y in its projection; it cannot carry speed limits or the closed flag, so it refuses a map
// that has them rather than drop them silently.
[[nodiscard]] Status format_wyp(const Map& m, WypVersion version, std::string& out);

}  // namespace fsae::control::map
