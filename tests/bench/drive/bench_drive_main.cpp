// fsae-bench-drive: the whole mission on the simulated car, in-process and faster than real
// time. A lap is recorded by driving it (the ghost driver on the true pose; waypoints every
// 5.5 m from OUR fused position, as the original recorded them, and the cones our lidar sees
// as landmarks), the car is stopped, and in the same world the estimation and control
// libraries drive it alone: the simulated devices' bytes decoded by our drivers, the ESKF's
// estimate (corrected by the landmarks, control/localisation) into control_step, its command
// to the simulated Arduino on its own protocol.
//
//   fsae-bench-drive [--quick] [--json] [--no-landmarks] [--scenarios DIR]
// Prints, per scenario, controller and GPS profile: the paper's metric (mean over waypoints of
// the driven path's closest approach, and the closest of them; paper: 0.80 m and 0.10 m) on the
// fused position as the paper measured it and on the true position, true cross-track RMS and
// maximum against the true path driven while recording (and RMS against the map's chords),
// lap time, peak lateral acceleration, fence-post clearance and the control step's p99.
// --json ends with one line of the figures (the configured controller's, the worse
// scenario). Nothing is asserted.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/cli.hpp"
#include "control/control_params.hpp"
#include "control/control_step.hpp"
#include "control/localisation/landmark_offset.hpp"
#include "control/map/geo.hpp"
#include "control/map/recorder.hpp"
#include "estimation/eskf/eskf.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/bench/drive/path_distance.hpp"
#include "tests/bench/drive/sightings.hpp"
#include "tests/bench/estimation/series.hpp"
#include "tests/bench/estimation/sim_drive.hpp"

namespace fsae::bench {
namespace {

using Clock = std::chrono::steady_clock;
namespace cm = control::map;

struct Settings {
  estimation::EskfParams eskf;
  control::ControlParams control;
  double record_speed_mps = 5.0;
};

// The estimator as fsae-control runs it: every IMU sample and fix, one estimate per call.
class Navigator {
 public:
  explicit Navigator(const Settings& s, const sim::Scenario& scenario)
      : eskf_(tuned(s, scenario)) {}
  void attach(DriveEvents& ev) {
    ev.on_imu = [this](const estimation::ImuInput& in) { eskf_.on_imu(in); };
    ev.on_gps = [this](const estimation::GpsInput& f, const sim::GpsFixRecord&) {
      eskf_.on_gps(f);
    };
  }
  [[nodiscard]] estimation::NavEstimate estimate(std::int64_t t) const { return eskf_.estimate(t); }

 private:
  static estimation::EskfParams tuned(const Settings& s, const sim::Scenario& scenario) {
    estimation::EskfParams p = s.eskf;
    p.wheelbase_m = scenario.vehicle.wheelbase_m;
    p.antenna_from_rear_axle_m = scenario.vehicle.wheelbase_m - scenario.vehicle.cg_to_front_m;
    return p;
  }
  estimation::Eskf eskf_;
};

// A recorded lap: the map, and the true path the car drove while it was recorded (in the
// map's frame, every 0.2 m), which is what following the map means: drive where the car was
// driven. The map's own positions carry the GPS error of the recording.
struct Recording {
  std::unique_ptr<cm::Map> map;
  std::vector<cm::EnuPoint> true_path;
};

// The ghost drives one lap at the recording speed from the start line while the recorder takes
// our fused position, then stops the car where the lap ends (back at the start on a lap). The
// world goes on from there for the drive: the GPS error the drive sees is the recording's,
// continued, not a replay of the same sequence (a second world from the same seed would repeat
// the recording's bias at the same times and hide most of what a map recorded earlier costs).
Recording record_lap(SimDrive& drive, Navigator& nav, const sim::Scenario& scenario,
                     const Settings& s) {
  DriveEvents ev;
  nav.attach(ev);
  cm::MapRecorder recorder(s.control.recording);
  bool started = false;
  const double lap_m = scenario.track.length_m();
  double driven = 0, last_e = 0, last_n = 0;
  bool done = false;
  std::vector<std::pair<double, double>> truth;  // the scenario's ENU
  auto keep_truth = [&] {
    const sim::VehicleState& v = drive.world().vehicle().state();
    if (truth.empty() ||
        std::hypot(v.x_m - truth.back().first, v.y_m - truth.back().second) >= 0.2) {
      truth.emplace_back(v.x_m, v.y_m);
    }
  };
  ev.every_10ms = [&](std::int64_t t) {
    if (done) return;
    const estimation::NavEstimate e = nav.estimate(t);
    if (e.stale() || static_cast<double>(t) * 1e-9 < 4.0) return;
    const estimation::Geodetic g = drive.frame().to_geodetic({e.east_m, e.north_m, 0});
    if (!started) {
      started = recorder.start({g.lat_deg, g.lon_deg}).ok();
      last_e = e.east_m, last_n = e.north_m;
      if (started) keep_truth();
      return;
    }
    (void)recorder.update({g.lat_deg, g.lon_deg});
    keep_truth();
    driven += std::hypot(e.east_m - last_e, e.north_m - last_n);
    last_e = e.east_m, last_n = e.north_m;
    if (driven >= lap_m - 0.5 * s.control.recording.spacing_m) done = true;
  };
  // Landmarks: each sighting merged into a running mean within 1 m (the cones stand 4.6 m
  // apart), in the map's frame as the recording's fused pose places it, like the waypoints.
  struct Landmark {
    double sum_e = 0, sum_n = 0;
    int hits = 0;
  };
  std::vector<Landmark> landmarks;
  std::vector<cm::EnuPoint> seen;
  ev.on_objects = [&](const drivers::ibeo::IbeoObjectList& list) {
    if (!started || done) return;
    const estimation::NavEstimate e = nav.estimate(drive.world().now_ns());
    const Frames f{drive.frame(), cm::LocalFrame(recorder.map().datum)};
    const SightingPose at = pose_at_sighting(e, f, list, scenario.utc_start_ns);
    place_objects(list, at.at, at.heading_rad, scenario.lidar.mount_x_m, kLandmarkRangeM, seen);
    for (const cm::EnuPoint& p : seen) {
      auto it = std::find_if(landmarks.begin(), landmarks.end(), [&](const Landmark& l) {
        return std::hypot(l.sum_e / l.hits - p.east_m, l.sum_n / l.hits - p.north_m) < 1.0;
      });
      if (it == landmarks.end()) it = landmarks.insert(landmarks.end(), Landmark{});
      it->sum_e += p.east_m, it->sum_n += p.north_m, ++it->hits;
    }
  };
  ev.driver = [&](std::int64_t, drivers::lowlevel::ActuatorCommand& cmd) {
    if (!done) return false;  // the ghost drives
    cmd = {};
    cmd.brake_cmd = 160;
    return true;
  };
  const double end_s = 8.0 + lap_m / s.record_speed_mps * 1.2;
  for (double t_s = 0.1; t_s < end_s + 10.0; t_s += 0.1) {
    drive.run_until(static_cast<std::int64_t>(t_s * 1e9), ev);
    const sim::VehicleState& v = drive.world().vehicle().state();
    if (done && std::hypot(v.vx_mps, v.vy_mps) < 0.01) break;
  }
  recorder.stop();
  auto m = std::make_unique<cm::Map>(recorder.map());
  m->closed = scenario.track.closed();
  for (const Landmark& l : landmarks) {
    // Seen in three scans at least (a quarter of a second), as detected posts are.
    if (l.hits >= 3 && m->detected_count < m->detected_posts.size()) {
      m->detected_posts[m->detected_count++] = {l.sum_e / l.hits, l.sum_n / l.hits};
    }
  }
  // An operator's fence post beside the route (a hazard marked by the road), 1.5 m beyond the
  // fence distance from the middle waypoint's line: driving past must not come within the
  // fence distance (or the run stops in an emergency and the lap is not finished).
  if (m->waypoint_count >= 3 && m->fence_count < m->fence_posts.size()) {
    const std::size_t i = m->waypoint_count / 2;
    const cm::EnuPoint a = m->waypoints[i - 1].pos, b = m->waypoints[i + 1].pos;
    const double dx = b.east_m - a.east_m, dy = b.north_m - a.north_m, len = std::hypot(dx, dy);
    const double off = s.control.supervision.fence_distance_m + 1.5;
    m->fence_posts[m->fence_count++] = {m->waypoints[i].pos.east_m + off * dy / len,
                                        m->waypoints[i].pos.north_m - off * dx / len};
  }
  Recording r{std::move(m), {}};
  const Frames frames{drive.frame(), cm::LocalFrame(r.map->datum)};
  for (const auto& [east_m, north_m] : truth) r.true_path.push_back(frames.to_map(east_m, north_m));
  return r;
}

struct DriveFigures {
  double paper_mean_fused = NAN, paper_closest_fused = NAN;
  double paper_mean_true = NAN, paper_closest_true = NAN;
  double xtrack_rms = NAN, xtrack_max = NAN;  // true position against the true recorded path
  double xtrack_map_rms = NAN;                // true position against the map's chords
  double lap_s = NAN, peak_lat_g = 0, fence_clearance_m = INFINITY;
  std::vector<double> step_us;
  bool finished = false;
  std::size_t waypoints = 0;
};

// Control drives the recorded map from where the recording stopped, engaged 2 s later (the
// operator loads the map and starts the run).
DriveFigures drive_lap(SimDrive& drive, Navigator& nav, const Settings& s, const Recording& rec,
                       control::LateralController lateral, bool landmarks_on, double time_limit_s) {
  const cm::Map& recorded = *rec.map;
  std::vector<cm::EnuPoint> chords;
  for (const cm::Waypoint& w : recorded.route()) chords.push_back(w.pos);
  control::ControlConfig cfg;
  (void)control::make_control_config(s.control, cfg);
  cfg.lateral = lateral;
  auto prepared = std::make_unique<control::PreparedMap>();
  control::prepare_map(recorded, cfg.speed, *prepared);
  const Frames frames{drive.frame(), cm::LocalFrame(recorded.datum)};
  const std::int64_t start_ns = drive.world().now_ns();
  DriveEvents ev;
  nav.attach(ev);
  control::ControlState state;
  control::ControlOutput out;
  DriveFigures f;
  f.waypoints = recorded.waypoint_count;
  std::vector<double> closest_fused(recorded.waypoint_count, INFINITY), closest_true(closest_fused);
  double xt2 = 0, xm2 = 0;
  std::size_t xn = 0;
  std::int64_t engaged_at = -1;
  // The map-relative correction from the landmarks recorded with the map (none on the paper
  // loop, whose lines the lidar does not see: the fused position is used as it is).
  control::localisation::LandmarkOffsetState offset;
  std::vector<cm::EnuPoint> seen;
  ev.on_objects = [&](const drivers::ibeo::IbeoObjectList& list) {
    if (!landmarks_on || recorded.detected_count == 0) return;
    const std::int64_t t = drive.world().now_ns();
    const estimation::NavEstimate e = nav.estimate(t);
    if (e.stale()) return;
    const sim::Scenario& scenario = drive.world().scenario();
    const SightingPose p = pose_at_sighting(e, frames, list, scenario.utc_start_ns);
    place_objects(list, p.at, p.heading_rad, scenario.lidar.mount_x_m, kLandmarkRangeM, seen);
    (void)control::localisation::landmark_offset_update(
        s.control.landmarks, offset, recorded.detected(), seen, e.pos_sigma_m, t);
  };
  ev.every_10ms = [&](std::int64_t t) {
    const estimation::NavEstimate e = nav.estimate(t);
    control::ControlInput in;
    in.now_ns = t;
    in.estimate.stamp_ns = t;
    in.estimate.position = frames.to_map(e.east_m, e.north_m);
    in.estimate.position.east_m += offset.offset.east_m;
    in.estimate.position.north_m += offset.offset.north_m;
    in.estimate.heading_rad = e.heading_rad;
    in.estimate.speed_mps = e.speed_mps;
    in.estimate.yaw_rate_radps = e.yaw_rate_radps;
    in.estimate.stale = e.stale();
    in.sensors = {e.gps_stale, e.imu_stale, false};
    in.gate.driving_allowed = true;
    in.engage = t - start_ns >= 2'000'000'000 && !f.finished;
    const auto t0 = Clock::now();
    out = control::control_step(cfg, *prepared, state, in);
    f.step_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    if (out.mode != control::ControlMode::following) return;
    if (engaged_at < 0) engaged_at = t;
    const sim::VehicleState& v = drive.world().vehicle().state();
    const cm::EnuPoint truth = frames.to_map(v.x_m, v.y_m);
    for (std::size_t i = 0; i < recorded.waypoint_count; ++i) {
      const cm::EnuPoint w = recorded.waypoints[i].pos;
      closest_fused[i] =
          std::min(closest_fused[i], std::hypot(in.estimate.position.east_m - w.east_m,
                                                in.estimate.position.north_m - w.north_m));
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
    for (std::size_t k = 0; k < recorded.fence_count; ++k) {
      const cm::EnuPoint p = recorded.fence_posts[k];
      f.fence_clearance_m = std::min(
          f.fence_clearance_m, std::hypot(truth.east_m - p.east_m, truth.north_m - p.north_m));
    }
    if (out.laps >= 1 || out.finished) {
      f.finished = true;
      f.lap_s = static_cast<double>(t - engaged_at) * 1e-9;
    }
  };
  ev.driver = [&](std::int64_t, drivers::lowlevel::ActuatorCommand& cmd) {
    // Control's normalised command in the Arduino's raw units: steering -128..127 (+ right),
    // throttle or brake 0..255.
    cmd.steer_cmd =
        std::clamp(static_cast<int>(std::lround(out.command.steering * 127.0)), -128, 127);
    cmd.throttle_cmd =
        std::clamp(static_cast<int>(std::lround(out.command.throttle * 255.0)), 0, 255);
    cmd.brake_cmd = std::clamp(static_cast<int>(std::lround(out.command.brake * 255.0)), 0, 255);
    if (cmd.brake_cmd > 0) cmd.throttle_cmd = 0;
    return true;
  };
  drive.run_until(start_ns + static_cast<std::int64_t>(time_limit_s * 1e9), ev);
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
  return c == control::LateralController::stanley ? "Stanley" : "heading PID";
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Closed-loop drive on the simulated car"};
  bool quick = false, json = false;
  std::string scenarios = "config/scenarios";
  app.add_flag("--quick", quick, "The paper loop only, heading PID and Stanley, consumer GPS");
  app.add_flag("--json", json, "End with one line of JSON figures");
  bool no_landmarks = false;
  app.add_flag("--no-landmarks", no_landmarks,
               "No lidar: the map holds no landmarks and the fused position is used as it is "
               "(about 60 times faster)");
  app.add_option("--scenarios", scenarios, "Folder of the scenario files");
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  CLI11_PARSE(app, argc, argv);
  Settings settings;
  fsae::config::Loader loader;
  loader.bind(estimation::eskf_section(), settings.eskf);
  control::bind_control_params(loader, settings.control);
  if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;

  const bool landmarks = !no_landmarks;
  nlohmann::json summary = nlohmann::json::object();
  std::vector<double> all_steps;
  std::printf("%-11s %-11s %-8s %6s %6s %7s %6s %6s %6s %6s %6s %6s %7s %5s\n", "scenario",
              "controller", "gps", "pm_fus", "pm_min", "pm_true", "xt_rms", "xt_max", "xt_map",
              "lap_s", "lat_g", "fence", "step_us", "wpts");
  // The JSON's figures are the configured controller's, the worst of both scenarios (the
  // paper's metric: on the paper's loop with the consumer GPS, as the paper measured it).
  control::ControlConfig configured;
  (void)control::make_control_config(settings.control, configured);
  const std::vector<std::string> names = quick
                                             ? std::vector<std::string>{"paper-loop"}
                                             : std::vector<std::string>{"paper-loop", "autocross"};
  for (const std::string& name : names) {
    for (const bool rtk : {false, true}) {
      if (quick && rtk) continue;
      sim::Scenario scenario = sim::load_scenario(scenarios + "/" + name + ".toml");
      scenario.gps = rtk ? sim::rtk_gps_profile() : sim::gps_profile_section().defaults();
      std::fprintf(stderr, "fsae-bench-drive: %s, %s GPS: recording a lap\n", name.c_str(),
                   rtk ? "RTK" : "consumer");
      const double limit_s = 10.0 + scenario.track.length_m() / 2.0;
      for (const auto lateral :
           {control::LateralController::heading_pid, control::LateralController::stanley}) {
        // Each controller gets the same mission: the world and the recording are deterministic.
        SimDrive drive(scenario, {{0, 0}, {2.0, settings.record_speed_mps}}, landmarks);
        Navigator nav(settings, scenario);
        const Recording recorded = record_lap(drive, nav, scenario, settings);
        const DriveFigures f =
            drive_lap(drive, nav, settings, recorded, lateral, landmarks, limit_s);
        all_steps.insert(all_steps.end(), f.step_us.begin(), f.step_us.end());
        std::printf(
            "%-11s %-11s %-8s %6.2f %6.2f %7.2f %6.3f %6.2f %6.2f %6.1f %6.2f %6.2f %7.2f %5zu%s\n",
            name.c_str(), name_of(lateral), rtk ? "RTK" : "consumer", f.paper_mean_fused,
            f.paper_closest_fused, f.paper_mean_true, f.xtrack_rms, f.xtrack_max, f.xtrack_map_rms,
            f.lap_s, f.peak_lat_g, f.fence_clearance_m, percentile(f.step_us, 0.99), f.waypoints,
            f.finished ? "" : "  (lap not finished)");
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
  summary["fence_distance_m"] = settings.control.supervision.fence_distance_m;
  summary["control_step_us_p99"] = percentile(all_steps, 0.99);
  std::printf(
      "\npm_fus/pm_min: the paper's metric on the fused position (paper 0.80 m mean, 0.10 m "
      "closest; target mean <= 0.30 m); pm_true: on the true position; xt_rms/xt_max: true "
      "position against the true path driven while recording (targets RMS <= 0.5 m consumer, "
      "<= 0.10 m RTK); xt_map: true position against the map's waypoint chords (RMS, for "
      "comparison: the map holds the recording's GPS error); fence: closest true approach to "
      "the map's fence post (m, fence distance %.2f); step_us: control step p99; all runs p99 "
      "%.2f us (target <= 20)\n",
      settings.control.supervision.fence_distance_m, percentile(all_steps, 0.99));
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
