#pragma once
// GeoJSON (RFC 7946) export and import of maps, for Leaflet, Foxglove, QGIS and friends.
//
// Export: a FeatureCollection of Points with a "kind" property: "datum" (altitude_m), each
// "waypoint" (index, optional speed_limit_mps, optional left_edge_m and right_edge_m, the road
// edges), each "fence_post" and "detected_post"; plus one LineString of kind "route" for display
// and, when the map has one, a LineString of kind "racing_line" (its points, read back). The
// collection's properties carry "closed". Import reads that back. From other tools it also takes:
// Points without "kind" as waypoints, or, when no waypoint Point is present, the first LineString
// as the route; with no datum feature the first waypoint becomes the datum. Coordinates are
// [longitude, latitude].

#include <string>
#include <string_view>

#include "control/map/map_types.hpp"

namespace fsae::control::map {

[[nodiscard]] Status format_geojson(const Map& m, std::string& out);

// Errors read "<source>: <what>" or "<source>: feature <n>: <what>", and for JSON syntax
// "<source>:<line>:<column>: <parser's message>".
[[nodiscard]] Status parse_geojson(std::string_view text, std::string_view source, Map& out);

}  // namespace fsae::control::map
