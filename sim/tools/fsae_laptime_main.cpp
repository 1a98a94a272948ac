// fsae-laptime: the minimum-lap-time bound of a track for the simulated car (issue 17).
//   fsae-laptime TRACK [--json] [--every M] [--scenario-dir DIR] [--config FILE] [--set K=V]
// TRACK: a scenario .toml path, or a name in config/scenarios. The car is [vehicle.dynamics]
// (with the scenario's own [vehicle.dynamics] overrides, as fsae-sim loads it) and [vehicle]'s
// declared wheelbase; the line's width and margin and the grip fraction are [control.racing].
// Prints the bound, the line's length and the speed along it every M metres; --json prints one
// line of figures instead. Exit 0 on success, 1 for a track or car the bound refuses (the
// message names it), 2 for a bad command line.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "config/cli.hpp"
#include "control/racing/lap_bound.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/tools/racing_inputs.hpp"

namespace {

using namespace fsae;
namespace racing = control::racing;

constexpr double kG = racing::kGravityMps2;

nlohmann::json figures(const std::string& name, const racing::LapBound& b,
                       const racing::RacingConfig& rc) {
  const auto& p = b.profile;
  return {{"track", name},
          {"bound_s", p.lap_time_s},
          {"line_length_m", b.line.length_m},
          {"min_curvature_line_s", b.min_curvature_lap_s},
          {"centre_line_s", b.centre_lap_s},
          {"length_weight_pm3", b.length_weight_pm3},
          {"centre_length_m", b.corridor.centre_length_m},
          {"closed", b.corridor.closed},
          {"grip_fraction", rc.grip_fraction},
          {"peak_lat_g", p.peak_lat_accel_mps2 / kG},
          {"peak_accel_g", p.peak_accel_mps2 / kG},
          {"peak_decel_g", p.peak_decel_mps2 / kG},
          {"min_radius_m", b.min_radius_m},
          {"turning_radius_m", b.turning_radius_m},
          {"centre_sq_curvature_1pm", b.centre_squared_curvature},
          {"line_sq_curvature_1pm", b.line_squared_curvature},
          {"line_solver_converged", b.line.solver_converged},
          {"line_solver_steps", b.line.solver_iterations},
          {"profile_converged", p.converged},
          {"profile_passes", {p.forward_passes, p.backward_passes}}};
}

void print_table(const std::string& name, const racing::LapBound& b, const racing::RacingConfig& rc,
                 double every_m) {
  const auto& p = b.profile;
  std::printf("fsae-laptime: %s, %s track, centre line %.1f m\n", name.c_str(),
              b.corridor.closed ? "closed" : "open", b.corridor.centre_length_m);
  std::printf(
      "bound %.2f s on a %.1f m line (grip fraction %.2f, car %.2f m "
      "wide, margin %.2f m)\n",
      p.lap_time_s, b.line.length_m, rc.grip_fraction, rc.car_width_m, rc.edge_margin_m);
  std::printf(
      "the same profile on the minimum-curvature line %.2f s, on the centre line %.2f s; "
      "line's length weight %g /m^3\n",
      b.min_curvature_lap_s, b.centre_lap_s, b.length_weight_pm3);
  std::printf(
      "peak lateral %.2f g, accel %.2f g, decel %.2f g; tightest radius %.1f m "
      "(turning circle %.1f m)\n",
      p.peak_lat_accel_mps2 / kG, p.peak_accel_mps2 / kG, p.peak_decel_mps2 / kG, b.min_radius_m,
      b.turning_radius_m);
  std::printf("integral of curvature^2: centre line %.4f /m, racing line %.4f /m\n\n",
              b.centre_squared_curvature, b.line_squared_curvature);
  std::printf("%9s %9s %9s %9s %10s %9s %9s %7s %7s\n", "line_m", "east_m", "north_m", "offset_m",
              "radius_m", "speed_mps", "limit_mps", "lat_g", "long_g");
  double s = 0, next = 0;
  for (std::size_t i = 0; i < p.speed_mps.size(); ++i) {
    if (s + 1e-9 >= next) {
      const double k = b.line.curvature_1pm[i];
      std::printf("%9.1f %9.2f %9.2f %9.2f %10.1f %9.2f %9.2f %7.2f %7.2f\n", s, b.line.east_m[i],
                  b.line.north_m[i], b.line.offset_m[i], std::abs(k) > 1e-4 ? 1.0 / k : INFINITY,
                  p.speed_mps[i], p.limit_speed_mps[i], p.lat_accel_mps2[i] / kG,
                  p.long_accel_mps2[i] / kG);
      next += every_m;
    }
    if (i < b.line.segment_m.size()) s += b.line.segment_m[i];
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fsae-laptime: the minimum-lap-time bound of a scenario's track"};
  std::string track;
  bool json = false;
  double every_m = 10.0;
  std::string scenario_dir = "config/scenarios";
  app.add_option("TRACK", track, "Scenario .toml, or a name in --scenario-dir")->required();
  app.add_flag("--json", json, "One JSON line of figures instead of the table");
  app.add_option("--every", every_m, "Table row spacing along the line (m)")
      ->check(CLI::Range(0.1, 1000.0));
  app.add_option("--scenario-dir", scenario_dir, "Where scenario names are looked up");
  config::CliOptions config_options;
  config::add_config_options(app, config_options);
  CLI11_PARSE(app, argc, argv);

  sim::VehicleParams vehicle;
  racing::RacingConfig rc;
  config::Loader loader;
  sim::bind_vehicle_params(loader, vehicle);
  loader.bind(racing::racing_section(), rc);
  try {
    if (config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "fsae-laptime: %s\n", e.what());
    return 2;
  }
  try {
    const auto path = sim::tools::resolve_scenario(track, scenario_dir);
    const sim::Scenario scenario = sim::load_scenario(path, &vehicle);
    const racing::LapBound bound =
        racing::compute_lap_bound(sim::tools::track_input_from(scenario.track),
                                  sim::tools::car_limits_from(scenario.vehicle), rc);
    const std::string name = scenario.name.empty() ? path.stem().string() : scenario.name;
    if (json) {
      std::puts(figures(name, bound, rc).dump().c_str());
    } else {
      print_table(name, bound, rc, every_m);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-laptime: %s: %s\n", track.c_str(), e.what());
    return 1;
  }
  return 0;
}
