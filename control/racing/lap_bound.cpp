#include "control/racing/lap_bound.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace fsae::control::racing {

LapBound compute_lap_bound(const TrackInput& track, const CarLimits& car,
                           const RacingConfig& config) {
  check_car_limits(car);
  LapBound b;
  b.corridor =
      make_corridor(track, config.spacing_m, 0.5 * config.car_width_m, config.edge_margin_m);
  b.line = minimum_curvature_line(b.corridor);
  const RacingLine centre = centre_line(b.corridor);
  b.centre_squared_curvature = squared_curvature_integral(centre.curvature_1pm, centre.segment_m);
  b.line_squared_curvature = squared_curvature_integral(b.line.curvature_1pm, b.line.segment_m);

  b.turning_radius_m = turning_radius_m(car);
  b.min_radius_m = std::numeric_limits<double>::infinity();
  std::size_t tightest = 0;
  for (std::size_t i = 0; i < b.line.curvature_1pm.size(); ++i) {
    const double k = std::abs(b.line.curvature_1pm[i]);
    if (k > 0 && 1.0 / k < b.min_radius_m) {
      b.min_radius_m = 1.0 / k;
      tightest = i;
    }
  }
  if (b.min_radius_m < b.turning_radius_m) {
    const auto& q = b.corridor.points[tightest];
    std::ostringstream s;
    s << "track too tight for the car at station " << q.station_m << " m (E " << q.east_m
      << ", N " << q.north_m << ", after track point " << q.source_point
      << "): the tightest line inside the edges turns on a " << b.min_radius_m
      << " m radius, below the car's turning circle of " << b.turning_radius_m
      << " m (wheelbase " << car.wheelbase_m << " m, lock " << car.steer_lock_rad << " rad)";
    throw TooTightError(s.str(), q.station_m, b.min_radius_m);
  }

  ProfileOptions options;
  options.grip_fraction = config.grip_fraction;
  options.closed = track.closed;
  compute_qss_profile(b.line.curvature_1pm, b.line.segment_m, car, options, b.profile);
  return b;
}

}  // namespace fsae::control::racing
