// fsae-bench-drive: the whole mission on the simulated car, in-process and faster than real
// time, through the one control cycle (car/cycle) that fsae-control runs. A lap is recorded by
// driving it (the ghost driver on the true pose, the cycle in record mode: waypoints every
// 5.5 m from OUR fused position, as the original recorded them, and the cones our lidar sees as
// landmarks), the car is stopped, the map is loaded and in the same world the cycle drives it
// alone in autonomous mode: the simulated devices' bytes decoded by our parsers, the cycle's
// raw command to the simulated Arduino on its own protocol (tests/car/sim_cycle.hpp).
//
//   fsae-bench-drive [--quick] [--json] [--no-landmarks] [--scenarios DIR]
//                    [--controllers heading_pid,stanley,lqr]
// Prints, per scenario, controller and GPS profile: the paper's metric (mean over waypoints of
// the driven path's closest approach, and the closest of them; paper: 0.80 m and 0.10 m) on the
// fused position as the paper measured it and on the true position, true cross-track RMS and
// maximum against the true path driven while recording (and RMS against the map's chords),
// lap time, peak lateral acceleration, fence-post clearance and the whole cycle step's p99.
// --json ends with one line of the figures (the configured controller's, the worse
// scenario) and, under "runs", every run's figures (tests/golden compares them). Nothing is
// asserted.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "car/adapt/sightings.hpp"
#include "car/cycle/control_cycle.hpp"
#include "config/cli.hpp"
#include "control/control_step.hpp"
#include "control/map/geo.hpp"
#include "control/racing/racing_params.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/bench/drive/map_edges.hpp"
#include "tests/bench/drive/path_distance.hpp"
#include "tests/bench/drive/race_figures.hpp"
#include "tests/bench/estimation/series.hpp"
#include "tests/car/sim_cycle.hpp"

namespace fsae::bench {
namespace {

namespace cm = control::map;
using car::test::SimCycle;

struct Settings {
  car::CycleConfig cycle;
  control::racing::RacingConfig racing = control::racing::racing_section().defaults();
  double record_speed_mps = 5.0;
  // Issue 17 item 2: the recorded map gets the scenario's road widths and its racing line
  // (false: the recorded centre line, as before).
  bool racing_line = true;
};

// A recorded lap: the map, and the true path the car drove while it was recorded (in the
// map's frame, every 0.2 m), which is what following the map means: drive where the car was
// driven. The map's own positions carry the GPS error of the recording.
struct Recording {
  std::unique_ptr<cm::Map> map;
  std::vector<cm::EnuPoint> true_path;
};

// The ghost drives one lap at the recording speed from the start line while the cycle records
// our fused position, then a person's brake stops the car where the lap ends (back at the start
// on a lap). The world goes on from there for the drive: the GPS error the drive sees is the
// recording's, continued, not a replay of the same sequence (a second world from the same seed
// would repeat the recording's bias at the same times and hide most of what a map recorded
// earlier costs).
Recording record_lap(SimCycle& sc, const sim::Scenario& scenario, const Settings& s) {
  const double lap_m = scenario.track.length_m();
  double driven = 0, last_e = 0, last_n = 0;
  bool asked = false, started = false, done = false, saved = false;
  std::unique_ptr<cm::Map> m;
  std::vector<std::pair<double, double>> truth;  // the scenario's ENU
  auto keep_truth = [&] {
    const sim::VehicleState& v = sc.drive().world().vehicle().state();
    if (truth.empty() ||
        std::hypot(v.x_m - truth.back().first, v.y_m - truth.back().second) >= 0.2) {
      truth.emplace_back(v.x_m, v.y_m);
    }
  };
  sc.ghost_drives = true;
  sc.after_step = [&](std::int64_t t, const car::CycleOutputs& out) {
    for (std::size_t i = 0; i < out.reply_count; ++i) {
      // Refused (the estimate not ready yet): ask again.
      if (out.replies[i].refusal != 0 && !started) asked = false;
    }
    if (out.recording_ready) {
      m = std::make_unique<cm::Map>(sc.cycle().recorded_map());
      sc.cycle().release_recording();
      saved = true;
    }
    const msg::VehicleState& v = out.state;
    if (!asked && static_cast<double>(t + 10'000'000) * 1e-9 >= 4.0) {
      sc.send(sc.set_mode(msg::CarMode::record));
      asked = true;
    }
    if (done || v.car_mode != static_cast<std::uint8_t>(msg::CarMode::record) || v.estimate_stale ||
        v.waypoints == 0) {
      return;
    }
    if (!started) {  // the cycle started the recording here
      started = true;
      last_e = v.east_m, last_n = v.north_m;
      keep_truth();
      return;
    }
    keep_truth();
    driven += std::hypot(v.east_m - last_e, v.north_m - last_n);
    last_e = v.east_m, last_n = v.north_m;
    if (driven >= lap_m - 0.5 * s.cycle.control.recording.spacing_m) {
      done = true;
      sc.ghost_brake = true;  // the person at the wheel stops the car
      sc.send(sc.command(msg::OperatorCommandKind::save_recording));
    }
  };
  const double end_s = 8.0 + lap_m / s.record_speed_mps * 1.2;
  for (double t_s = 0.1; t_s < end_s + 10.0; t_s += 0.1) {
    sc.run_until(static_cast<std::int64_t>(t_s * 1e9));
    const sim::VehicleState& v = sc.drive().world().vehicle().state();
    if (done && saved && std::hypot(v.vx_mps, v.vy_mps) < 0.01) break;
  }
  sc.after_step = nullptr;
  if (!m) m = std::make_unique<cm::Map>();  // nothing recorded: an empty map the load refuses
  m->closed = scenario.track.closed();
  const car::adapt::MapFrames map_frames{sc.drive().frame(), cm::LocalFrame(m->datum)};
  std::vector<cm::EnuPoint> true_path;
  for (const auto& [east_m, north_m] : truth)
    true_path.push_back(map_frames.to_map(east_m, north_m));
  if (s.racing_line && m->waypoint_count >= 3) {
    const std::string e = add_racing_line(scenario.track, map_frames, true_path,
                                          control::control_car(s.cycle.control), s.racing, *m);
    if (!e.empty()) std::fprintf(stderr, "fsae-bench-drive: no racing line: %s\n", e.c_str());
  }
  // An operator's fence post beside the route (a hazard marked by the road), 1.5 m beyond the
  // fence distance from the middle waypoint's line: driving past must not come within the
  // fence distance (or the run stops in an emergency and the lap is not finished).
  if (m->waypoint_count >= 3 && m->fence_count < m->fence_posts.size()) {
    const std::size_t i = m->waypoint_count / 2;
    const cm::EnuPoint a = m->waypoints[i - 1].pos, b = m->waypoints[i + 1].pos;
    const double dx = b.east_m - a.east_m, dy = b.north_m - a.north_m, len = std::hypot(dx, dy);
    // On a line the car may be anywhere up to the edge less half its width and the margin:
    // the post stands as far beyond that.
    const double line_m = m->racing_line_count > 0 ? std::max(0.0, m->waypoints[i].right_edge_m -
                                                                       0.5 * s.racing.car_width_m -
                                                                       s.racing.edge_margin_m)
                                                   : 0.0;
    const double off = line_m + s.cycle.control.supervision.fence_distance_m + 1.5;
    m->fence_posts[m->fence_count++] = {m->waypoints[i].pos.east_m + off * dy / len,
                                        m->waypoints[i].pos.north_m - off * dx / len};
  }
  return Recording{std::move(m), std::move(true_path)};
}

struct DriveFigures {
  double paper_mean_fused = NAN, paper_closest_fused = NAN;
  double paper_mean_true = NAN, paper_closest_true = NAN;
  double xtrack_rms = NAN, xtrack_max = NAN;  // true position against the true recorded path
  double xtrack_map_rms = NAN;                // true position against the map's chords
  // lap_s: a closed track's second lap, flying, as the bound is (a closed lap's bound is
  // periodic: it starts at the speed it finishes with); standing_lap_s: the first, from rest
  // and merging onto the line. An open track has the first only.
  double lap_s = NAN, standing_lap_s = NAN, peak_lat_g = 0, fence_clearance_m = INFINITY;
  // Issue 17: the body's closest approach to a track edge and to a cone, cones touched, and
  // the peak longitudinal acceleration (either sign).
  double edge_clearance_m = INFINITY, cone_clearance_m = INFINITY, peak_long_g = 0;
  std::size_t cones_touched = 0;
  std::vector<double> step_us;
  bool finished = false;
  std::size_t waypoints = 0;
};

// The cycle drives the recorded map from where the recording stopped, engaged 2 s later (the
// operator loads the map and starts the run).
DriveFigures drive_lap(SimCycle& sc, const Recording& rec, const sim::Scenario& scenario,
                       const Body& body, double time_limit_s) {
  const cm::Map& recorded = *rec.map;
  std::vector<cm::EnuPoint> chords;
  for (const cm::Waypoint& w : recorded.route()) chords.push_back(w.pos);
  const car::adapt::MapFrames frames{sc.drive().frame(), cm::LocalFrame(recorded.datum)};
  const std::int64_t start_ns = sc.drive().world().now_ns();
  const std::uint16_t laps_timed = recorded.closed ? 2 : 1;
  if (const std::string e = sc.cycle().offer_map_blocking(recorded, 1); !e.empty()) {
    std::fprintf(stderr, "fsae-bench-drive: the recorded map is refused: %s\n", e.c_str());
  }
  sc.ghost_brake = false;
  sc.ghost_drives = false;
  DriveFigures f;
  f.waypoints = recorded.waypoint_count;
  std::vector<double> closest_fused(recorded.waypoint_count, INFINITY), closest_true(closest_fused);
  double xt2 = 0, xm2 = 0;
  std::size_t xn = 0;
  std::int64_t engaged_at = -1, lap_one_at = -1;
  bool asked = false;
  std::vector<double> cones_now;
  std::vector<bool> touched(scenario.obstacles.size(), false);
  sc.time_steps = &f.step_us;
  sc.after_step = [&](std::int64_t t, const car::CycleOutputs& out) {
    if (!asked && t + 10'000'000 - start_ns >= 2'000'000'000) {
      sc.send(sc.set_mode(msg::CarMode::autonomous, laps_timed));
      asked = true;
    }
    const msg::VehicleState& st = out.state;
    if (st.control_mode != static_cast<std::uint8_t>(control::ControlMode::following)) return;
    if (engaged_at < 0) engaged_at = t;
    const sim::VehicleState& v = sc.drive().world().vehicle().state();
    const cm::EnuPoint truth = frames.to_map(v.x_m, v.y_m);
    for (std::size_t i = 0; i < recorded.waypoint_count; ++i) {
      const cm::EnuPoint w = recorded.waypoints[i].pos;
      closest_fused[i] =
          std::min(closest_fused[i], std::hypot(st.east_m - w.east_m, st.north_m - w.north_m));
      closest_true[i] =
          std::min(closest_true[i], std::hypot(truth.east_m - w.east_m, truth.north_m - w.north_m));
    }
    const double d = distance_to_polyline(rec.true_path, recorded.closed, truth);
    const double dm = distance_to_polyline(chords, recorded.closed, truth);
    xt2 += d * d;
    xm2 += dm * dm;
    ++xn;
    f.xtrack_max = std::isnan(f.xtrack_max) ? d : std::max(f.xtrack_max, d);
    f.peak_lat_g = std::max(f.peak_lat_g, std::fabs(v.ay_body_mps2) / 9.80665);
    f.peak_long_g = std::max(f.peak_long_g, std::fabs(v.ax_body_mps2) / 9.80665);
    f.edge_clearance_m = std::min(f.edge_clearance_m,
                                  edge_clearance_m(scenario.track, body, v.x_m, v.y_m, v.yaw_rad));
    cone_clearances_m(scenario.obstacles, body, v.x_m, v.y_m, v.yaw_rad, cones_now);
    for (std::size_t k = 0; k < cones_now.size(); ++k) {
      f.cone_clearance_m = std::min(f.cone_clearance_m, cones_now[k]);
      touched[k] = touched[k] || cones_now[k] <= 0.0;
    }
    for (std::size_t k = 0; k < recorded.fence_count; ++k) {
      const cm::EnuPoint p = recorded.fence_posts[k];
      f.fence_clearance_m = std::min(
          f.fence_clearance_m, std::hypot(truth.east_m - p.east_m, truth.north_m - p.north_m));
    }
    if (st.laps >= 1 && lap_one_at < 0) {
      lap_one_at = t;
      f.standing_lap_s = static_cast<double>(t - engaged_at) * 1e-9;
    }
    if (st.laps >= laps_timed && !f.finished) {
      f.finished = true;
      f.lap_s = laps_timed == 1 ? f.standing_lap_s : static_cast<double>(t - lap_one_at) * 1e-9;
    }
  };
  // In half-second steps, ending with the timed lap (the car's stop after it is not the lap's).
  const std::int64_t end_ns = start_ns + static_cast<std::int64_t>(time_limit_s * 1e9);
  for (std::int64_t t = start_ns; t < end_ns && !f.finished;) {
    t = std::min(end_ns, t + 500'000'000);
    sc.run_until(t);
  }
  sc.after_step = nullptr;
  sc.time_steps = nullptr;
  f.cones_touched = static_cast<std::size_t>(std::count(touched.begin(), touched.end(), true));
  if (xn > 0) {
    f.xtrack_rms = std::sqrt(xt2 / static_cast<double>(xn));
    f.xtrack_map_rms = std::sqrt(xm2 / static_cast<double>(xn));
  }
  auto finite_mean = [](const std::vector<double>& v, double& mean, double& low) {
    double sum = 0;
    std::size_t n = 0;
    for (const double x : v) {
      if (std::isfinite(x)) sum += x, ++n, low = std::isnan(low) ? x : std::min(low, x);
    }
    mean = n ? sum / static_cast<double>(n) : NAN;
  };
  finite_mean(closest_fused, f.paper_mean_fused, f.paper_closest_fused);
  finite_mean(closest_true, f.paper_mean_true, f.paper_closest_true);
  return f;
}

const char* name_of(control::LateralController c) {
  switch (c) {
    case control::LateralController::stanley:
      return "Stanley";
    case control::LateralController::lqr:
      return "LQR";
    case control::LateralController::heading_pid:
      break;
  }
  return "heading PID";
}

// control.steering.controller's own names, the JSON's keys.
const char* lateral_key(control::LateralController c) {
  switch (c) {
    case control::LateralController::stanley:
      return "stanley";
    case control::LateralController::lqr:
      return "lqr";
    case control::LateralController::heading_pid:
      break;
  }
  return "heading_pid";
}

}  // namespace

// One mission: record a lap, drive it with `cycle`.
DriveFigures mission(const sim::Scenario& scenario, const car::CycleConfig& cycle,
                     const Settings& settings, bool landmarks) {
  SimCycle sc(scenario, {{0, 0}, {2.0, settings.record_speed_mps}}, cycle, landmarks);
  const Recording recorded = record_lap(sc, scenario, settings);
  // Two laps of a closed track (the second is timed) at no less than 2 m/s, after 10 s to start.
  return drive_lap(sc, recorded, scenario, body_of(scenario, settings.racing),
                   10.0 + scenario.track.length_m());
}

sim::Scenario load(const std::string& dir, const std::string& name, bool rtk) {
  sim::Scenario scenario = sim::load_scenario(dir + "/" + name + ".toml");
  scenario.gps = rtk ? sim::rtk_gps_profile() : sim::gps_profile_section().defaults();
  return scenario;
}

void keep_worst(nlohmann::json& summary, const char* key, double x, bool larger_is_worse) {
  if (!summary.contains(key) || summary[key].is_null()) {
    summary[key] = x;
    return;
  }
  const double prev = summary[key].get<double>();
  summary[key] = larger_is_worse ? std::max(prev, x) : std::min(prev, x);
}

// Lap time against edge margin as the grip rule's fraction rises (paper loop, RTK, the
// configured controller).
void grip_sweep(const Settings& settings, const std::string& dir, bool landmarks) {
  const sim::Scenario scenario = load(dir, "paper-loop", true);
  const double bound = lap_bound_s(scenario, settings.racing);
  std::printf("\ngrip sweep (paper-loop, RTK, control.grip.rule = grip; bound %.2f s):\n", bound);
  std::printf("%-8s %6s %7s %7s %7s %6s %6s\n", "fraction", "lap_s", "lap/bnd", "edge_m", "cone_m",
              "lat_g", "long_g");
  for (const double fraction : {0.4, 0.5, 0.6, 0.7, 0.8, 1.0}) {
    car::CycleConfig cycle = settings.cycle;
    cycle.control.grip.rule = "grip";
    cycle.control.grip.grip_fraction = fraction;
    const DriveFigures f = mission(scenario, cycle, settings, landmarks);
    std::printf("%-8.2f %6.2f %7.3f %7.2f %7.2f %6.2f %6.2f%s\n", fraction, f.lap_s,
                f.lap_s / bound, f.edge_clearance_m, f.cone_clearance_m, f.peak_lat_g,
                f.peak_long_g, f.finished ? "" : "  (lap not finished)");
  }
}

int run(int argc, char** argv) {
  CLI::App app{"Closed-loop drive on the simulated car"};
  bool quick = false, json = false;
  std::string scenarios = "config/scenarios";
  app.add_flag("--quick", quick, "The paper loop only, consumer GPS");
  app.add_flag("--json", json, "End with one line of JSON figures");
  bool no_landmarks = false;
  app.add_flag("--no-landmarks", no_landmarks,
               "No lidar: the map holds no landmarks and the fused position is used as it is "
               "(about 60 times faster)");
  app.add_option("--scenarios", scenarios, "Folder of the scenario files");
  std::vector<std::string> controllers{"heading_pid", "stanley", "lqr"};
  app.add_option("--controllers", controllers,
                 "Lateral controllers to drive (control.steering.controller's names)")
      ->delimiter(',')
      ->check(CLI::IsMember({"heading_pid", "stanley", "lqr"}));
  bool centre_line = false;
  app.add_flag("--centre-line", centre_line,
               "Maps without road edges: drive the recorded centre line (before issue 17 item 2)");
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  CLI11_PARSE(app, argc, argv);
  Settings settings;
  settings.racing_line = !centre_line;
  fsae::config::Loader loader;
  car::bind_cycle_config(loader, settings.cycle);
  loader.bind(control::racing::racing_section(), settings.racing);
  settings.cycle.lidar_layers = car::default_cycle_config().lidar_layers;
  if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;

  const bool landmarks = !no_landmarks;
  nlohmann::json summary = nlohmann::json::object();
  std::vector<double> all_steps;
  std::printf(
      "%-11s %-11s %-8s %6s %6s %7s %6s %6s %6s %6s %6s %6s %7s %5s %6s %7s %6s %6s %4s %6s\n",
      "scenario", "controller", "gps", "pm_fus", "pm_min", "pm_true", "xt_rms", "xt_max", "xt_map",
      "lap_s", "lat_g", "fence", "step_us", "wpts", "bnd_s", "lap/bnd", "edge_m", "cone_m", "hit",
      "lon_g");
  // The JSON's figures are the configured controller's, the worst of both scenarios (the
  // paper's metric: on the paper's loop with the consumer GPS, as the paper measured it).
  control::ControlConfig configured;
  (void)control::make_control_config(settings.cycle.control, configured);
  const std::vector<std::string> names = quick
                                             ? std::vector<std::string>{"paper-loop"}
                                             : std::vector<std::string>{"paper-loop", "autocross"};
  for (const std::string& name : names) {
    for (const bool rtk : {false, true}) {
      if (quick && rtk) continue;
      const sim::Scenario scenario = load(scenarios, name, rtk);
      const double bound_s = lap_bound_s(scenario, settings.racing);
      std::fprintf(stderr, "fsae-bench-drive: %s, %s GPS: recording a lap\n", name.c_str(),
                   rtk ? "RTK" : "consumer");
      for (const std::string& controller : controllers) {
        // Each controller gets the same mission: the world and the recording are deterministic.
        car::CycleConfig cycle = settings.cycle;
        cycle.control.steering.controller = controller;
        control::ControlConfig chosen;
        (void)control::make_control_config(cycle.control, chosen);
        const control::LateralController lateral = chosen.lateral;
        const DriveFigures f = mission(scenario, cycle, settings, landmarks);
        all_steps.insert(all_steps.end(), f.step_us.begin(), f.step_us.end());
        // An unfinished lap has no lap time: its ratio is reported as not met.
        const double over = f.finished ? f.lap_s / bound_s : INFINITY;
        std::printf(
            "%-11s %-11s %-8s %6.2f %6.2f %7.2f %6.3f %6.2f %6.2f %6.1f %6.2f %6.2f %7.2f %5zu "
            "%6.2f %7.3f %6.2f %6.2f %4zu %6.2f%s\n",
            name.c_str(), name_of(lateral), rtk ? "RTK" : "consumer", f.paper_mean_fused,
            f.paper_closest_fused, f.paper_mean_true, f.xtrack_rms, f.xtrack_max, f.xtrack_map_rms,
            f.lap_s, f.peak_lat_g, f.fence_clearance_m, percentile(f.step_us, 0.99), f.waypoints,
            bound_s, over, f.edge_clearance_m, f.cone_clearance_m, f.cones_touched, f.peak_long_g,
            f.finished ? "" : "  (lap not finished)");
        // Every run's figures from simulated time, for the golden check (tests/golden).
        summary["runs"][name][rtk ? "rtk" : "consumer"][lateral_key(lateral)] = {
            {"paper_metric_mean_fused_m", f.paper_mean_fused},
            {"paper_metric_closest_fused_m", f.paper_closest_fused},
            {"paper_metric_mean_true_m", f.paper_mean_true},
            {"xtrack_rms_true_m", f.xtrack_rms},
            {"xtrack_max_true_m", f.xtrack_max},
            {"xtrack_rms_map_m", f.xtrack_map_rms},
            {"lap_s", f.lap_s},
            {"standing_lap_s", f.standing_lap_s},
            {"peak_lat_g", f.peak_lat_g},
            {"peak_long_g", f.peak_long_g},
            {"fence_clearance_m", f.fence_clearance_m},
            {"bound_s", bound_s},
            {"edge_clearance_m", f.edge_clearance_m},
            {"cones_touched", f.cones_touched},
            {"waypoints", f.waypoints},
            {"finished", f.finished}};
        // A track with no cones has no cone figure (JSON has no infinity).
        if (std::isfinite(f.cone_clearance_m)) {
          summary["runs"][name][rtk ? "rtk" : "consumer"][lateral_key(lateral)]
                 ["cone_clearance_m"] = f.cone_clearance_m;
        }
        // Issue 17's figures: the worst over tracks and both controllers.
        keep_worst(summary, rtk ? "lap_over_bound_rtk" : "lap_over_bound_consumer", over, true);
        keep_worst(summary, "min_edge_clearance_m", f.edge_clearance_m, false);
        summary["cones_touched"] = summary.value("cones_touched", std::size_t{0}) + f.cones_touched;
        if (lateral == configured.lateral) {
          if (name == "paper-loop" && !rtk) {
            summary["paper_metric_mean_m"] = f.paper_mean_fused;
            summary["paper_metric_closest_m"] = f.paper_closest_fused;
          }
          const char* key = rtk ? "xtrack_rms_true_m_rtk" : "xtrack_rms_true_m_consumer";
          // An unfinished lap has no figure worth keeping: report it as not met.
          const double x = f.finished ? f.xtrack_rms : INFINITY;
          summary[key] = summary.contains(key) ? std::max(summary[key].get<double>(), x) : x;
        }
        if (std::isfinite(f.fence_clearance_m)) {
          const double prev = summary.value("fence_min_clearance_m", INFINITY);
          summary["fence_min_clearance_m"] = std::min(prev, f.fence_clearance_m);
        }
      }
    }
  }
  summary["fence_distance_m"] = settings.cycle.control.supervision.fence_distance_m;
  summary["cycle_step_us_p99"] = percentile(all_steps, 0.99);
  std::printf(
      "\npm_fus/pm_min: the paper's metric on the fused position (paper 0.80 m mean, 0.10 m "
      "closest; target mean <= 0.30 m); pm_true: on the true position; xt_rms/xt_max: true "
      "position against the true path driven while recording (targets RMS <= 0.5 m consumer, "
      "<= 0.10 m RTK); xt_map: true position against the map's waypoint chords (RMS, for "
      "comparison: the map holds the recording's GPS error); fence: closest true approach to "
      "the map's fence post (m, fence distance %.2f); step_us: the whole cycle step's p99 (ESKF, "
      "lidar, control); all runs p99 %.2f us (target <= 1000: 10 %% of the 10 ms period)\n"
      "bnd_s: the track's minimum-lap-time bound (control/racing, the sim's car); lap/bnd: the "
      "second, flying lap of a closed track over it (targets <= 1.15 RTK, <= 1.30 consumer); "
      "edge_m / "
      "cone_m: the body's (%.2f m wide) closest approach to a track edge (target >= 0.3) and to "
      "a cone; hit: cones touched (target 0); lon_g: peak longitudinal g; speed rule: %s\n",
      settings.cycle.control.supervision.fence_distance_m, percentile(all_steps, 0.99),
      settings.racing.car_width_m, settings.cycle.control.grip.rule.c_str());
  if (!quick) grip_sweep(settings, scenarios, landmarks);
  if (json) std::printf("%s\n", summary.dump().c_str());
  return 0;
}

}  // namespace fsae::bench

int main(int argc, char** argv) {
  try {
    return fsae::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-bench-drive: %s\n", e.what());
    return 1;
  }
}
