#include "control/map/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "control/map/map_build.hpp"

namespace fsae::control::map {

MapRecorder::MapRecorder(const RecorderConfig& config)
    : config_(config), map_(std::make_unique<Map>()) {}

const char* to_string(RecordError e) noexcept {
  switch (e) {
    case RecordError::none:
      return "none";
    case RecordError::not_recording:
      return "not recording";
    case RecordError::bad_position:
      return "position is not a valid latitude/longitude";
    case RecordError::bad_datum:
      return "datum altitude is outside [-10000, 10000] m";
    case RecordError::too_far:
      return "position is too far from the datum";
    case RecordError::jump:
      return "position jumped";
    case RecordError::map_full:
      return "too many waypoints";
  }
  return "?";
}

RecordError MapRecorder::start_rt(const GeoPoint& here, double alt_m) noexcept {
  if (!valid_geo(here)) return RecordError::bad_position;
  if (!std::isfinite(alt_m) || std::abs(alt_m) > 10'000.0) return RecordError::bad_datum;
  const Datum datum{here.lat_deg, here.lon_deg, alt_m};
  clear(*map_);
  map_->datum = datum;
  map_->has_datum = true;
  frame_.emplace(datum);  // the datum was checked: cannot throw
  last_position_ = {};
  driven_since_waypoint_m_ = 0.0;
  recording_ = true;
  edges_.clear();
  add_waypoint(last_position_);
  return RecordError::none;
}

Status MapRecorder::start(const GeoPoint& here, double alt_m) {
  const Datum datum{here.lat_deg, here.lon_deg, alt_m};
  if (Status s = check_datum(datum); !s.ok()) return Status::failure("start: " + s.error);
  (void)start_rt(here, alt_m);
  return Status::success();
}

RecordError MapRecorder::to_local_rt(const GeoPoint& here, EnuPoint& out) const noexcept {
  if (!recording_) return RecordError::not_recording;
  if (!valid_geo(here)) return RecordError::bad_position;
  out = frame_->to_enu(here);
  if (!std::isfinite(out.east_m) || !std::isfinite(out.north_m)) return RecordError::bad_position;
  return range_m(out) > kMaxRangeFromDatum_m ? RecordError::too_far : RecordError::none;
}

Status MapRecorder::to_local(const GeoPoint& here, EnuPoint& out) const {
  if (!recording_) return Status::failure("not recording");
  if (!valid_geo(here)) return Status::failure("position is not a valid latitude/longitude");
  out = frame_->to_enu(here);
  return check_point(out);
}

RecordError MapRecorder::update_rt(const GeoPoint& here) noexcept {
  EnuPoint p;
  if (const RecordError e = to_local_rt(here, p); e != RecordError::none) return e;
  const double step_m =
      std::hypot(p.east_m - last_position_.east_m, p.north_m - last_position_.north_m);
  if (step_m > config_.max_step_m) {
    ++rejected_jumps_;
    last_jump_m_ = step_m;
    return RecordError::jump;
  }
  last_position_ = p;
  driven_since_waypoint_m_ += step_m;
  if (driven_since_waypoint_m_ < config_.spacing_m) return RecordError::none;
  // Carry the overshoot, so the spacing averages exactly spacing_m over a long drive.
  driven_since_waypoint_m_ =
      std::fmod(driven_since_waypoint_m_ - config_.spacing_m, config_.spacing_m);
  if (map_->waypoint_count >= kMaxWaypoints) return RecordError::map_full;
  add_waypoint(p);
  return RecordError::none;
}

Status MapRecorder::update(const GeoPoint& here) {
  EnuPoint p;
  if (Status s = to_local(here, p); !s.ok()) return s;
  switch (update_rt(here)) {
    case RecordError::none:
      return Status::success();
    case RecordError::jump:
      return Status::failure("position jumped " + std::to_string(last_jump_m_) + " m (at most " +
                             std::to_string(config_.max_step_m) + " m per update); ignored");
    case RecordError::map_full:
      return Status::failure("too many waypoints (at most " + std::to_string(kMaxWaypoints) + ")");
    case RecordError::not_recording:
    case RecordError::bad_position:
    case RecordError::bad_datum:
    case RecordError::too_far:
      break;  // to_local said so above
  }
  return Status::failure("position rejected");
}

Status MapRecorder::add_fence_post(const GeoPoint& here) {
  EnuPoint p;
  if (Status s = to_local(here, p); !s.ok()) return s;
  return append_point(*map_, PointKind::fence_post, p);
}

void MapRecorder::add_waypoint(const EnuPoint& p) noexcept {
  Waypoint& w = map_->waypoints[map_->waypoint_count++];
  w = Waypoint{p, 0.0, 0.0, 0.0};
  give_seen_edges(w);
}

void MapRecorder::give_seen_edges(Waypoint& w) const noexcept {
  const double radius_m = 0.5 * config_.spacing_m;
  if (w.left_edge_m <= 0) w.left_edge_m = edges_.nearest(EdgeSide::left, w.pos, radius_m);
  if (w.right_edge_m <= 0) w.right_edge_m = edges_.nearest(EdgeSide::right, w.pos, radius_m);
}

void MapRecorder::see_road_edge_rt(EdgeSide side, const GeoPoint& here, double heading_rad,
                                   double ahead_m, double distance_m) noexcept {
  EnuPoint car;
  if (!std::isfinite(heading_rad) || !std::isfinite(ahead_m) ||
      to_local_rt(here, car) != RecordError::none) {
    return;
  }
  // Compass heading: east is its sine, north its cosine.
  edges_.add(
      side,
      {car.east_m + ahead_m * std::sin(heading_rad), car.north_m + ahead_m * std::cos(heading_rad)},
      distance_m);
}

void MapRecorder::stop() noexcept {
  if (recording_) {
    // The lidar's reach (about 20 m) is inside the ring's 64 m and these few waypoints: at most
    // a few hundred distances, once.
    const auto first = static_cast<std::size_t>(std::ceil(kStartReach_m / config_.spacing_m)) + 1;
    for (std::size_t i = 0; i < std::min<std::size_t>(first, map_->waypoint_count); ++i) {
      give_seen_edges(map_->waypoints[i]);
    }
  }
  recording_ = false;
}

}  // namespace fsae::control::map
