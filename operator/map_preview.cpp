#include "operator/map_preview.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include "control/control_step.hpp"
#include "control/trajectory/route_curve.hpp"

namespace fsae::op {
namespace tj = control::trajectory;

PreviewConfig preview_config(const control::ControlParams& p,
                             const control::racing::RacingConfig& racing) {
  const double steer_rad = p.steering.max_steer_angle_deg * std::numbers::pi / 180.0;
  return {p.speed, std::tan(steer_rad) / p.stanley.wheelbase_m, 8, control::control_car(p), racing};
}

nlohmann::ordered_json preview_map(const msg::Map& edited, const PreviewConfig& c) {
  nlohmann::ordered_json errors = nlohmann::ordered_json::array();
  nlohmann::ordered_json spline = nlohmann::ordered_json::array();
  nlohmann::ordered_json infeasible = nlohmann::ordered_json::array();
  nlohmann::ordered_json racing_line = nlohmann::ordered_json::array();
  double racing_line_lap_s = 0;
  if (!edited.has_datum) errors.push_back("map has no datum");
  if (edited.waypoint_count < 2) {
    errors.push_back("map has " + std::to_string(edited.waypoint_count) +
                     " waypoints (at least 2)");
  }
  auto with_line = std::make_unique<msg::Map>(edited);
  if (edited.waypoint_count >= 2) {
    const control::racing::MapLineResult r =
        control::racing::set_racing_line(*with_line, c.car, c.racing);
    if (!r.ok()) errors.push_back(r.error);
    racing_line_lap_s = r.lap_s;
    for (const auto& p : with_line->racing_line()) {
      racing_line.push_back({{"east_m", p.east_m}, {"north_m", p.north_m}});
    }
  }
  double s_m = 0, lap_s = 0;
  auto prepared = std::make_unique<control::PreparedMap>();
  control::prepare_map(*with_line, c.speed, *prepared);
  // The route the car drives: the racing line's points when there is one.
  const msg::Map& m = prepared->map;
  const std::size_t n = m.waypoint_count;
  if (edited.waypoint_count >= 2 && n >= 2) {
    const tj::SpeedProfile& prof = prepared->profile;
    // Segment k ends at waypoint k; on a lap the segment into waypoint 0 closes it.
    const std::size_t first = m.closed && n > 2 ? 0 : 1;
    const std::size_t order_count = n - first;
    for (std::size_t step = 0; step < order_count; ++step) {
      const std::size_t next = m.closed && n > 2 ? (step + 1) % n : step + 1;
      tj::ProgressState ps;
      ps.next = next;
      ps.laps = next == 0 ? 1 : 0;
      const std::size_t prev = next == 0 ? n - 1 : next - 1;
      const msg::EnuPoint a = m.waypoints[prev].pos, b = m.waypoints[next].pos;
      const double chord_m = std::hypot(b.east_m - a.east_m, b.north_m - a.north_m);
      const double v0 = prof.speed_mps[prev], v1 = prof.speed_mps[next];
      for (int k = 0; k < c.samples_per_segment; ++k) {
        const double f = static_cast<double>(k) / c.samples_per_segment;
        const msg::EnuPoint q{a.east_m + f * (b.east_m - a.east_m),
                              a.north_m + f * (b.north_m - a.north_m)};
        const tj::RoutePoint r = tj::nearest_on_route(m, ps, q);
        if (!r.valid) continue;
        // cross_track_m is q's offset to the left of the curve: step back onto the curve.
        const double e = q.east_m + r.cross_track_m * std::cos(r.heading_rad);
        const double nn = q.north_m - r.cross_track_m * std::sin(r.heading_rad);
        const double v = v0 + f * (v1 - v0);
        const double s_here = s_m + f * chord_m;
        spline.push_back({{"east_m", e},
                          {"north_m", nn},
                          {"curvature_1pm", r.curvature_1pm},
                          {"speed_mps", v},
                          {"s_m", s_here}});
        if (std::abs(r.curvature_1pm) > c.max_curvature_1pm) {
          const double radius = 1.0 / std::abs(r.curvature_1pm);
          infeasible.push_back(
              {{"s_m", s_here},
               {"east_m", e},
               {"north_m", nn},
               {"why", "turn radius " + std::to_string(radius) + " m below the car's least " +
                           std::to_string(1.0 / c.max_curvature_1pm) + " m"}});
        }
      }
      const double v_mean = 0.5 * (v0 + v1);
      lap_s += v_mean > 1e-6 ? chord_m / v_mean : 0.0;
      s_m += chord_m;
    }
  }
  return {{"errors", errors},           {"spline", spline},
          {"infeasible", infeasible},   {"lap_s", lap_s},
          {"racing_line", racing_line}, {"racing_line_lap_s", racing_line_lap_s}};
}

}  // namespace fsae::op
