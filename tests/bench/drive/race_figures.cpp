#include "tests/bench/drive/race_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "control/racing/lap_bound.hpp"
#include "sim/tools/racing_inputs.hpp"

namespace fsae::bench {

double edge_clearance_m(const sim::Track& track, const Body& body, double x_m, double y_m,
                        double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double front = body.cg_to_front_m + body.overhang_m;
  const double rear = -(body.cg_to_rear_m + body.overhang_m);
  const double half = 0.5 * body.width_m;
  double least = std::numeric_limits<double>::infinity();
  for (const double fx : {front, rear}) {
    for (const double fy : {half, -half}) {
      const double e = x_m + fx * c - fy * s, n = y_m + fx * s + fy * c;
      const sim::TrackWhere w = track.locate(e, n);
      least = std::min(least, w.half_width_m - std::fabs(w.offset_m));
    }
  }
  return least;
}

void cone_clearances_m(const std::vector<sim::Obstacle>& cones, const Body& body, double x_m,
                       double y_m, double yaw_rad, std::vector<double>& out) {
  out.resize(cones.size());
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double front = body.cg_to_front_m + body.overhang_m;
  const double rear = body.cg_to_rear_m + body.overhang_m;
  const double half = 0.5 * body.width_m;
  for (std::size_t i = 0; i < cones.size(); ++i) {
    const sim::Obstacle& o = cones[i];
    // The cone's centre in the body frame, then its distance to the rectangle.
    const double de = o.east_m - x_m, dn = o.north_m - y_m;
    const double bx = de * c + dn * s, by = -de * s + dn * c;
    const double gx = std::max({0.0, bx - front, -rear - bx});
    const double gy = std::max(0.0, std::fabs(by) - half);
    out[i] = std::hypot(gx, gy) - 0.5 * std::hypot(o.length_m, o.width_m);
  }
}

double lap_bound_s(const sim::Scenario& scenario, const control::racing::RacingConfig& racing) {
  try {
    return control::racing::compute_lap_bound(sim::tools::track_input_from(scenario.track),
                                              sim::tools::car_limits_from(scenario.vehicle), racing)
        .profile.lap_time_s;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fsae-bench-drive: %s: no bound: %s\n", scenario.name.c_str(), e.what());
    return NAN;
  }
}

Body body_of(const sim::Scenario& scenario, const control::racing::RacingConfig& racing) {
  Body b;
  b.width_m = racing.car_width_m;
  b.cg_to_front_m = scenario.vehicle.cg_to_front_m;
  b.cg_to_rear_m = scenario.vehicle.wheelbase_m - scenario.vehicle.cg_to_front_m;
  return b;
}

}  // namespace fsae::bench
