#include "control/map/recorder.hpp"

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
  map_->waypoints[map_->waypoint_count++] =
      Waypoint{last_position_, 0.0, left_edge_m_, right_edge_m_};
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
  map_->waypoints[map_->waypoint_count++] = Waypoint{p, 0.0, left_edge_m_, right_edge_m_};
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

void MapRecorder::set_road_edges_rt(double left_edge_m, double right_edge_m) noexcept {
  // One side seen and not the other is kept as it is: the line refuses the waypoint by name.
  auto seen = [](double d) {
    return std::isfinite(d) && d > 0.0 && d <= kMaxEdgeDistance_m ? d : 0.0;
  };
  left_edge_m_ = seen(left_edge_m);
  right_edge_m_ = seen(right_edge_m);
}

void MapRecorder::stop() noexcept {
  recording_ = false;
}

}  // namespace fsae::control::map
