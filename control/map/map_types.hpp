#pragma once
// The map types as control/ names them: the records themselves are the contract in msg/map.hpp;
// Status is the outcome of the host-side map operations in this folder.

#include <string>
#include <utility>

#include "msg/map.hpp"

namespace fsae::control::map {

using msg::clear;
using msg::Datum;
using msg::EnuPoint;
using msg::GeoPoint;
using msg::kMaxDetectedPosts;
using msg::kMaxEdgeDistance_m;
using msg::kMaxFencePosts;
using msg::kMaxRacingLinePoints;
using msg::kMaxRangeFromDatum_m;
using msg::kMaxSpeedLimit_mps;
using msg::kMaxWaypoints;
using msg::Map;
using msg::Waypoint;

// The outcome of a host-side map operation: empty error means success. Messages name what was
// wrong, and for files "file:line: ..." (the house error format, config/README.md).
struct Status {
  std::string error;
  [[nodiscard]] bool ok() const { return error.empty(); }
  static Status success() { return {}; }
  static Status failure(std::string message) { return Status{std::move(message)}; }
};

}  // namespace fsae::control::map
