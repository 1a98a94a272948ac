#include "control/racing/lap_bound.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace fsae::control::racing {

namespace {

// The tightest point of a line: its radius and index (infinity, 0 for a straight line).
std::pair<double, std::size_t> tightest_point(const RacingLine& line) {
  double radius = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  for (std::size_t i = 0; i < line.curvature_1pm.size(); ++i) {
    const double k = std::abs(line.curvature_1pm[i]);
    if (k > 0 && 1.0 / k < radius) {
      radius = 1.0 / k;
      at = i;
    }
  }
  return {radius, at};
}

}  // namespace

LapBound compute_lap_bound(const TrackInput& track, const CarLimits& car,
                           const RacingConfig& config) {
  check_car_limits(car);
  LapBound b;
  b.corridor =
      make_corridor(track, config.spacing_m, 0.5 * config.car_width_m, config.edge_margin_m);
  b.turning_radius_m = turning_radius_m(car);
  ProfileOptions options;
  options.grip_fraction = config.grip_fraction;
  options.closed = track.closed;

  const RacingLine centre = centre_line(b.corridor);
  b.centre_squared_curvature = squared_curvature_integral(centre.curvature_1pm, centre.segment_m);
  SpeedProfile profile;
  compute_qss_profile(centre.curvature_1pm, centre.segment_m, car, options, profile);
  b.centre_lap_s = profile.lap_time_s;

  // The first weight is 0: the minimum-curvature line, the one refused if even it is too tight.
  bool found = false;
  std::vector<double> previous;  // each weight starts from the last one's line
  for (const double weight : kLengthWeights) {
    RacingLine line =
        minimum_curvature_line(b.corridor, weight, previous.empty() ? nullptr : &previous);
    previous = line.offset_m;
    const auto [radius, at] = tightest_point(line);
    if (radius < b.turning_radius_m) {
      if (weight > 0) continue;
      const auto& q = b.corridor.points[at];
      std::ostringstream s;
      s << "track too tight for the car at station " << q.station_m << " m (E " << q.east_m
        << ", N " << q.north_m << ", after track point " << q.source_point
        << "): the least-curved line inside the edges turns on a " << radius
        << " m radius, below the car's turning circle of " << b.turning_radius_m << " m (wheelbase "
        << car.wheelbase_m << " m, lock " << car.steer_lock_rad << " rad)";
      throw TooTightError(s.str(), q.station_m, radius);
    }
    compute_qss_profile(line.curvature_1pm, line.segment_m, car, options, profile);
    if (weight == 0) b.min_curvature_lap_s = profile.lap_time_s;
    if (!found || profile.lap_time_s < b.profile.lap_time_s) {
      found = true;
      b.line = std::move(line);
      b.profile = profile;
      b.min_radius_m = radius;
      b.length_weight_pm3 = weight;
    }
    if (!config.line_search) break;
  }
  b.line_squared_curvature = squared_curvature_integral(b.line.curvature_1pm, b.line.segment_m);
  return b;
}

}  // namespace fsae::control::racing
