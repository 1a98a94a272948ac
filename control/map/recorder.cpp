#include "control/map/recorder.hpp"

#include <cmath>
#include <string>

#include "control/map/map_build.hpp"

namespace fsae::control::map {

MapRecorder::MapRecorder(const RecorderConfig& config)
    : config_(config), map_(std::make_unique<Map>()) {}

Status MapRecorder::start(const GeoPoint& here, double alt_m) {
  const Datum datum{here.lat_deg, here.lon_deg, alt_m};
  if (Status s = check_datum(datum); !s.ok()) return Status::failure("start: " + s.error);
  clear(*map_);
  map_->datum = datum;
  map_->has_datum = true;
  frame_ = std::make_unique<LocalFrame>(datum);
  last_position_ = {};
  driven_since_waypoint_m_ = 0.0;
  recording_ = true;
  return append_waypoint(*map_, last_position_, 0.0);
}

Status MapRecorder::to_local(const GeoPoint& here, EnuPoint& out) const {
  if (!recording_) return Status::failure("not recording");
  if (!valid_geo(here)) return Status::failure("position is not a valid latitude/longitude");
  out = frame_->to_enu(here);
  return check_point(out);
}

Status MapRecorder::update(const GeoPoint& here) {
  EnuPoint p;
  if (Status s = to_local(here, p); !s.ok()) return s;
  const double step_m =
      std::hypot(p.east_m - last_position_.east_m, p.north_m - last_position_.north_m);
  if (step_m > config_.max_step_m) {
    ++rejected_jumps_;
    return Status::failure("position jumped " + std::to_string(step_m) + " m (at most " +
                           std::to_string(config_.max_step_m) + " m per update); ignored");
  }
  last_position_ = p;
  driven_since_waypoint_m_ += step_m;
  if (driven_since_waypoint_m_ < config_.spacing_m) return Status::success();
  // Carry the overshoot, so the spacing averages exactly spacing_m over a long drive.
  driven_since_waypoint_m_ =
      std::fmod(driven_since_waypoint_m_ - config_.spacing_m, config_.spacing_m);
  return append_waypoint(*map_, p, 0.0);
}

Status MapRecorder::add_fence_post(const GeoPoint& here) {
  EnuPoint p;
  if (Status s = to_local(here, p); !s.ok()) return s;
  return append_point(*map_, PointKind::fence_post, p);
}

void MapRecorder::stop() {
  recording_ = false;
}

}  // namespace fsae::control::map
