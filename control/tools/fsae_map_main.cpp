// fsae-map: check and convert map files off the car (host side).
//   fsae-map check FILE...          parse each map, print a summary, exit 1 on the first error
//   fsae-map convert IN OUT [--version 1|2|3]
//                                   IN: .wyp (any version, including the original's) or GeoJSON;
//                                   OUT: by extension (.geojson/.json or .wyp), saved atomically
//   fsae-map racing-line IN OUT     the racing line inside IN's road edges ([control.racing]:
//                                   car width, margin; [vehicle.dynamics]: turning circle, grip),
//                                   stored in OUT (.wyp version 3 or GeoJSON); a map without edges,
//                                   a road narrower than the car or tighter than its turning circle
//                                   is refused with the waypoint and the reason (exit 1)
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "config/cli.hpp"
#include "control/control_params.hpp"
#include "control/map/map_file.hpp"
#include "control/racing/map_line.hpp"
#include "control/trajectory/speed_profile.hpp"

namespace {

using namespace fsae::control;

void summarise(const std::string& path, const map::Map& m, const trajectory::SpeedConfig& speed) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < m.waypoint_count; ++i) {
    length_m += std::hypot(m.waypoints[i].pos.east_m - m.waypoints[i - 1].pos.east_m,
                           m.waypoints[i].pos.north_m - m.waypoints[i - 1].pos.north_m);
  }
  if (m.closed && m.waypoint_count > 1) {
    const auto& a = m.waypoints[m.waypoint_count - 1].pos;
    length_m +=
        std::hypot(m.waypoints[0].pos.east_m - a.east_m, m.waypoints[0].pos.north_m - a.north_m);
  }
  auto profile = std::make_unique<trajectory::SpeedProfile>();
  trajectory::build_speed_profile(m, speed, *profile);
  double slowest = speed.max_speed_mps;
  for (std::size_t i = 0; i + (m.closed ? 0 : 1) < m.waypoint_count; ++i) {
    slowest = std::min(slowest, profile->speed_mps[i]);
  }
  std::printf(
      "%s: datum %.9f, %.9f; %zu waypoints (%s, %.1f m), %zu fence posts, %zu detected posts; "
      "slowest planned speed %.2f m/s\n",
      path.c_str(), m.datum.lat_deg, m.datum.lon_deg, m.waypoint_count,
      m.closed ? "closed lap" : "open", length_m, m.fence_count, m.detected_count,
      m.waypoint_count > 0 ? slowest : 0.0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Check and convert fsae-auto map files (.wyp, the original's .wyp, GeoJSON)"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  app.require_subcommand(0, 1);
  std::vector<std::string> check_files;
  auto* check = app.add_subcommand("check", "Parse maps and print a summary of each");
  check->add_option("files", check_files, "Map files")->required();
  std::string in_path;
  std::string out_path;
  int version = 2;
  auto* convert = app.add_subcommand("convert", "Read one map and save it in another format");
  convert->add_option("in", in_path, "Input map")->required();
  convert->add_option("out", out_path, "Output map (.wyp, .geojson or .json)")->required();
  convert->add_option("--version", version, "Version of a .wyp output (1 = the original's)")
      ->check(CLI::IsMember({1, 2, 3}));
  std::string line_in;
  std::string line_out;
  auto* line = app.add_subcommand("racing-line", "Compute the racing line inside a map's edges");
  line->add_option("in", line_in, "Input map with road edges")->required();
  line->add_option("out", line_out, "Output map (.wyp or .geojson/.json)")->required();
  CLI11_PARSE(app, argc, argv);

  ControlParams params;
  racing::RacingConfig racing_config{};
  fsae::config::Loader loader;
  bind_control_params(loader, params);
  loader.bind(racing::racing_section(), racing_config);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const fsae::config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  auto m = std::make_unique<map::Map>();
  if (check->parsed()) {
    for (const auto& f : check_files) {
      if (const map::Status s = map::load_map_file_blocking(f, *m); !s.ok()) {
        std::cerr << s.error << "\n";
        return 1;
      }
      summarise(f, *m, params.speed);
    }
    return 0;
  }
  if (convert->parsed()) {
    if (map::Status s = map::load_map_file_blocking(in_path, *m); !s.ok()) {
      std::cerr << s.error << "\n";
      return 1;
    }
    const auto v = static_cast<map::WypVersion>(version);
    if (map::Status s = map::save_map_file_blocking(out_path, *m, v); !s.ok()) {
      std::cerr << s.error << "\n";
      return 1;
    }
    summarise(out_path, *m, params.speed);
    return 0;
  }
  if (line->parsed()) {
    if (map::Status s = map::load_map_file_blocking(line_in, *m); !s.ok()) {
      std::cerr << s.error << "\n";
      return 1;
    }
    if (!m->has_edges()) {
      std::cerr << line_in
                << ": no waypoint has road edges (left_edge_m, right_edge_m): no racing line\n";
      return 1;
    }
    const racing::MapLineResult r = racing::set_racing_line(*m, control_car(params), racing_config);
    if (!r.ok()) {
      std::cerr << line_in << ": " << r.error << "\n";
      return 1;
    }
    if (map::Status s = map::save_map_file_blocking(line_out, *m); !s.ok()) {
      std::cerr << s.error << "\n";
      return 1;
    }
    std::printf(
        "%s: racing line of %zu points, %.1f m, tightest radius %.2f m, car's side at least "
        "%.2f m from an edge; bound lap %.2f s at grip fraction %.2f\n",
        line_out.c_str(), m->racing_line_count, r.length_m, r.min_radius_m, r.min_clearance_m,
        r.lap_s, racing_config.grip_fraction);
    return 0;
  }
  std::cerr << app.help();
  return 2;
}
