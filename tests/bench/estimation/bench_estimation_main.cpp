// fsae-bench-estimation: the estimators on the simulated car, in-process and faster than real
// time, fixed seeds (the scenarios'), every figure next to the paper's. Ours (the ESKF, the road
// edges) run inside the one control cycle fsae-control runs (tests/car/sim_cycle.hpp); the
// paper's heading fusion and filter, which the car does not run, are fed beside it from the
// same decoded messages through the same adapters (car/adapt).
//
//   fsae-bench-estimation [--quick] [--json] [--scenarios DIR]
//     heading error against truth binned by speed (paper Figure 2) for the raw GPS course, the
//     IMU, the paper's fusion and ours; position error for raw GPS, the paper's filter and ours
//     (total RMS and high-frequency RMS: the error minus its 30 s moving mean); road-edge error
//     mean +- sd on the grassed and the curbed road; compute time per cycle step, and per step
//     that processed a scan.
//   --json ends the output with one line of the figures, and under "terms" the terms
//   behind them (tests/golden compares every one from simulated time).
// Nothing is asserted: targets are printed beside the figures.

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "car/adapt/gps_input.hpp"
#include "car/adapt/sensor_inputs.hpp"
#include "config/cli.hpp"
#include "estimation/angles.hpp"
#include "estimation/heading/paper_heading_fusion.hpp"
#include "estimation/paper_filter/paper_filter.hpp"
#include "estimation/road_edges/road_edges.hpp"
#include "sim/scenario/scenario.hpp"
#include "tests/bench/estimation/figure_csv.hpp"
#include "tests/bench/estimation/series.hpp"
#include "tests/bench/estimation/summary.hpp"
#include "tests/car/sim_cycle.hpp"

namespace fsae::bench {
namespace {

using car::test::SimCycle;
using estimation::kDegToRad;
using estimation::kRadToDeg;

double compass_from_yaw(double yaw_enu) {
  return estimation::wrap_two_pi(estimation::kPi / 2 - yaw_enu);
}

struct Params {
  car::CycleConfig cycle;  // ours: [vehicle], [estimation.eskf], [estimation.road_edges], ...
  estimation::HeadingParams heading;
  estimation::PaperFilterParams paper;
};

struct NavFigures {
  BinnedRms gps_course, imu, paper, ours;  // heading errors, deg
  std::vector<Sample2> raw_pos, paper_pos, ours_pos;
  std::vector<TrackRow> track;  // every 10 ms, for the paper's Figure 13
  std::vector<GpsRow> gps;
  std::vector<double> step_us;
  double duration_s = 0;
};

NavFigures run_navigation(const sim::Scenario& scenario, const Params& params, double end_s) {
  // Stand, crawl, then speed up in steps (the paper's Figure 2 drive varied its speed and
  // stopped several times), stop again, and drive on.
  const SpeedSchedule schedule = {{0, 0},     {15, 1.0},  {35, 2.5},  {55, 4.0}, {75, 6.0},
                                  {110, 8.0}, {150, 0.0}, {170, 5.0}, {230, 0}};
  SimCycle sc(scenario, schedule, params.cycle);
  estimation::HeadingParams hp = params.heading;  // its geometry from [vehicle], as the ESKF's
  hp.wheelbase_m = params.cycle.vehicle.wheelbase_m;
  hp.antenna_from_rear_axle_m = params.cycle.vehicle.antenna_from_rear_axle_m();
  estimation::PaperHeadingFusion fusion(estimation::make_heading_config(hp));
  estimation::PaperFilter paper(params.paper);

  NavFigures f;
  double last_imu_heading = 0;
  bool have_imu = false;
  DriveEvents& ev = sc.extra;
  ev.on_imu = [&](const drivers::xsens::XsensData& data) {
    estimation::ImuInput in;
    if (!car::adapt::to_imu_input(data, in)) return;
    if (in.heading_rad) {
      (void)fusion.on_imu_heading(in.time_ns, *in.heading_rad);
      last_imu_heading = *in.heading_rad;
      have_imu = true;
      // The paper's filter takes the IMU's acceleration in the earth frame (its orientation
      // matrix, magnetic heading included).
      const double sr = std::sin(in.roll_rad), cr = std::cos(in.roll_rad);
      const double sp = std::sin(in.pitch_rad), cp = std::cos(in.pitch_rad);
      const double* a = in.accel_mps2;
      const double fwd = cp * a[0] + sp * sr * a[1] + sp * cr * a[2];
      const double right = cr * a[1] - sr * a[2];
      const double h = *in.heading_rad;
      paper.on_accel(in.time_ns, std::sin(h) * fwd + std::cos(h) * right,
                     std::cos(h) * fwd - std::sin(h) * right);
    }
  };
  ev.on_gps = [&](const drivers::nmea::GpsEpoch& epoch, const sim::GpsFixRecord& rec) {
    const estimation::GpsInput fix =
        car::adapt::to_gps_input(epoch, sc.drive().frame(), sc.drive().steer_right_rad());
    const estimation::HeadingEstimate h =
        fusion.on_gps({fix.rx_time_ns, fix.course_rad, fix.speed_mps, fix.steer_rad});
    (void)paper.on_gps(fix.rx_time_ns, fix.east_m, fix.north_m,
                       fix.speed_mps * std::sin(h.heading_rad),
                       fix.speed_mps * std::cos(h.heading_rad));
    const double t_s = static_cast<double>(rec.epoch_ns) * 1e-9;
    f.gps.push_back({t_s, rec.east_m, rec.north_m, rec.true_east_m, rec.true_north_m});
    if (t_s > 20)
      f.raw_pos.push_back({t_s, rec.east_m - rec.true_east_m, rec.north_m - rec.true_north_m});
    const sim::Truth& at_epoch = sc.drive().world().truth().at_or_before(rec.epoch_ns);
    const double speed = std::hypot(at_epoch.ve_mps, at_epoch.vn_mps);
    if (fix.course_rad && t_s > 20) {
      f.gps_course.add(
          speed,
          estimation::angle_diff(*fix.course_rad, compass_from_yaw(at_epoch.yaw_rad)) * kRadToDeg);
    }
  };
  sc.time_steps = &f.step_us;
  sc.after_step = [&](std::int64_t t, const car::CycleOutputs&) {
    const double t_s = static_cast<double>(t) * 1e-9;
    const sim::VehicleState& s = sc.drive().world().vehicle().state();
    const estimation::NavEstimate& e = sc.cycle().estimate();  // estimate(t), as fsae-control's
    {
      const estimation::PaperFilterOutput p = paper.estimate(t);
      f.track.push_back({t_s, s.x_m, s.y_m, e.not_initialised ? NAN : e.east_m,
                         e.not_initialised ? NAN : e.north_m, p.initialised ? p.east_m : NAN,
                         p.initialised ? p.north_m : NAN});
    }
    if (t_s <= 20 || !have_imu) return;  // after start-up and the filters' convergence
    const double truth_h = compass_from_yaw(s.yaw_rad);
    const double speed = std::hypot(s.vx_mps, s.vy_mps);
    if (!e.not_initialised) {
      f.ours.add(speed, estimation::angle_diff(e.heading_rad, truth_h) * kRadToDeg);
      f.ours_pos.push_back({t_s, e.east_m - s.x_m, e.north_m - s.y_m});
    }
    f.imu.add(speed, estimation::angle_diff(last_imu_heading, truth_h) * kRadToDeg);
    f.paper.add(speed, estimation::angle_diff(fusion.estimate(t).heading_rad, truth_h) * kRadToDeg);
    const estimation::PaperFilterOutput p = paper.estimate(t);
    if (p.initialised) f.paper_pos.push_back({t_s, p.east_m - s.x_m, p.north_m - s.y_m});
  };
  sc.run_until(static_cast<std::int64_t>(end_s * 1e9));
  f.duration_s = end_s;
  return f;
}

struct EdgeRow {
  double t_s, estimate_m, measured_m, true_m, forward_m;
  int left, layer;
};

struct EdgeFigures {
  std::vector<double> err_m;
  std::vector<EdgeRow> rows;
  // One scan's lowest layer and the edges found in it (the paper's Figure 7).
  std::vector<estimation::LidarScanPoint> sample_points;
  double sample_t_s = NAN, sample_left_m = NAN, sample_right_m = NAN;
  std::vector<double> scan_us;
  std::size_t scans = 0, detections = 0, hidden = 0;
};

EdgeFigures run_edges(const sim::Scenario& scenario, const Params& params, double speed_mps,
                      double end_s) {
  const double sample_s = end_s / 2;  // the scan drawn for Figure 7
  SimCycle sc(scenario, {{0, 0}, {1.0, speed_mps}}, params.cycle);
  EdgeFigures f;
  std::vector<double> step_us;
  sc.time_steps = &step_us;
  // The scan the cycle processes next: its arrival and its rotation's times.
  std::int64_t scan_rx_ns = 0, scan_mid_utc_ns = 0;
  sc.extra.on_scan = [&](const drivers::ibeo::IbeoScan& scan) {
    scan_rx_ns = scan.rx_time_ns;
    scan_mid_utc_ns = (scan.start_time_unix_ns + scan.end_time_unix_ns) / 2;
  };
  std::uint64_t scans_seen = 0;
  sc.after_step = [&](std::int64_t, const car::CycleOutputs&) {
    if (sc.cycle().scans_processed() == scans_seen) return;
    scans_seen = sc.cycle().scans_processed();
    f.scan_us.push_back(step_us.back());
    const estimation::RoadEdges& e = sc.cycle().road_edges();
    const std::span<const estimation::LidarScanPoint> points = sc.cycle().last_scan_points();
    ++f.scans;
    const double t_s = static_cast<double>(scan_rx_ns) * 1e-9;
    if (t_s < 3.0) return;  // moving, filters settled
    if (f.sample_points.empty() && t_s >= sample_s && e.left.detected_this_scan &&
        e.right.detected_this_scan) {
      for (const estimation::LidarScanPoint& p : points) {
        if (p.layer == e.left.layer && p.echo == 0) f.sample_points.push_back(p);
      }
      f.sample_t_s = t_s;
      f.sample_left_m = e.left.distance_m;
      f.sample_right_m = e.right.distance_m;
    }
    // The scan was cast at the pose of the middle of its rotation (sent when it ends).
    const sim::Truth& pose =
        sc.drive().world().truth().at_or_before(scan_mid_utc_ns - scenario.utc_start_ns);
    for (const auto* side : {&e.left, &e.right}) {
      if (!side->detected_this_scan) continue;
      const TrueEdges truth = true_edges(sc.drive().world(), pose, side->forward_m);
      const bool left = side == &e.left;
      if (!(left ? truth.left_visible : truth.right_visible)) {
        ++f.hidden;
        continue;
      }
      f.err_m.push_back(side->distance_m - (left ? truth.left_m : truth.right_m));
      f.rows.push_back({t_s, side->distance_m, side->measured_m,
                        left ? truth.left_m : truth.right_m, side->forward_m, left ? 1 : 0,
                        side->layer});
      ++f.detections;
    }
  };
  sc.run_until(static_cast<std::int64_t>(end_s * 1e9));
  return f;
}

void print_heading_table(const NavFigures& f) {
  std::printf(
      "\nHeading error RMS (deg) against truth, by true speed (paper Figure 2: GPS\n"
      "course jitter falls with speed; IMU 2.6 deg mean deviation)\n");
  std::printf("  %-12s %9s %9s %9s %9s %8s\n", "speed m/s", "GPS crs", "IMU", "paper", "ours",
              "samples");
  for (std::size_t b = 0; b < kSpeedBins; ++b) {
    char label[32];
    if (b + 1 == kSpeedBins) {
      std::snprintf(label, sizeof label, ">= %.2g", kSpeedBinEdges[b]);
    } else {
      std::snprintf(label, sizeof label, "%.2g-%.2g", kSpeedBinEdges[b], kSpeedBinEdges[b + 1]);
    }
    std::printf("  %-12s %9.2f %9.2f %9.2f %9.2f %8zu\n", label, f.gps_course.rms(b), f.imu.rms(b),
                f.paper.rms(b), f.ours.rms(b), f.ours.n[b]);
  }
}

double rms_over(const BinnedRms& r, std::size_t from_bin, std::size_t to_bin) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t b = from_bin; b < to_bin; ++b) s += r.sum2[b], n += r.n[b];
  return n ? std::sqrt(s / static_cast<double>(n)) : NAN;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{"Estimation benchmarks on the simulated car"};
  bool quick = false, json = false;
  std::string scenarios = "config/scenarios";
  app.add_flag("--quick", quick, "Shorter drives (a smoke test)");
  app.add_flag("--json", json, "End with one line of JSON figures");
  app.add_option("--scenarios", scenarios, "Folder of the scenario files");
  std::string csv_dir;
  app.add_option("--csv-dir", csv_dir, "Write the figures' series as CSV files into this folder");
  // The estimators' parameters come from config (--config, --set), the geometry from [vehicle]
  // for the estimators and the simulated car alike.
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  CLI11_PARSE(app, argc, argv);
  Params params;
  fsae::config::Loader loader;
  car::bind_cycle_config(loader, params.cycle);
  params.cycle.lidar_layers = car::default_cycle_config().lidar_layers;
  loader.bind(estimation::heading_section(), params.heading);
  loader.bind(estimation::paper_filter_section(), params.paper);
  if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;

  const double nav_s = quick ? 90 : 240;
  std::fprintf(stderr, "fsae-bench-estimation: paper-loop, %.0f s of simulated driving\n", nav_s);
  const NavFigures nav =
      run_navigation(sim::load_scenario(scenarios + "/paper-loop.toml"), params, nav_s);
  print_heading_table(nav);
  const double moving = rms_over(nav.ours, 3, kSpeedBins);  // bins from 2 m/s up
  const double standstill = nav.ours.rms(0);
  std::printf(
      "  ours: %.2f deg above 2 m/s (target <= 1.0), %.2f deg at standstill (target <= 2.0)\n",
      moving, standstill);

  if (!csv_dir.empty()) {
    write_heading_csv(csv_dir, {&nav.gps_course, &nav.imu, &nav.paper, &nav.ours});
    write_track_csv(csv_dir, nav.track, nav.gps);
  }
  const PositionFigures raw = position_figures(nav.raw_pos, 30);
  const PositionFigures pap = position_figures(nav.paper_pos, 30);
  const PositionFigures our = position_figures(nav.ours_pos, 30);
  std::printf(
      "\nPosition error (m) against truth (paper: GPS 1.5 m mean deviation from the mean)\n");
  std::printf("  %-14s %9s %9s\n", "", "total RMS", "HF RMS");
  std::printf("  %-14s %9.3f %9.3f\n", "raw GPS", raw.total_rms, raw.hf_rms);
  std::printf("  %-14s %9.3f %9.3f\n", "paper filter", pap.total_rms, pap.hf_rms);
  std::printf("  %-14s %9.3f %9.3f\n", "ours (ESKF)", our.total_rms, our.hf_rms);
  // The GPS's slow bias: the 30 s moving mean of its error (its white noise averages out
  // over 150 fixes), the part no filter can remove.
  const double bias_rms = raw.lf_rms;
  const double raw_mean_dev = mean_deviation_from_mean(nav.raw_pos);
  const double hf_ratio = our.hf_rms / raw.hf_rms;
  const double total_over_bias = our.total_rms / bias_rms;
  std::printf(
      "  ours HF / raw HF = %.3f (target <= 0.2); ours total / GPS bias RMS %.3f m = %.3f "
      "(target <= 1.1)\n",
      hf_ratio, bias_rms, total_over_bias);

  const double edge_s = quick ? 12 : 25;
  std::fprintf(stderr, "fsae-bench-estimation: grass-road and curb-road, %.0f s each\n", edge_s);
  const EdgeFigures grass =
      run_edges(sim::load_scenario(scenarios + "/grass-road.toml"), params, 5.0, edge_s);
  const EdgeFigures curb =
      run_edges(sim::load_scenario(scenarios + "/curb-road.toml"), params, 5.0, edge_s);
  const MeanSd g = mean_sd(grass.err_m), c = mean_sd(curb.err_m);
  if (!csv_dir.empty()) {
    for (const auto& [name, ef] : {std::pair{"grass", &grass}, std::pair{"curb", &curb}}) {
      const CsvFile out(csv_dir + "/edges_" + name + ".csv",
                        "t_s,left,estimate_m,measured_m,true_m,forward_m,layer");
      for (const EdgeRow& r : ef->rows) {
        std::fprintf(out.get(), "%.3f,%d,%.4f,%.4f,%.4f,%.3f,%d\n", r.t_s, r.left, r.estimate_m,
                     r.measured_m, r.true_m, r.forward_m, r.layer);
      }
      write_scan_csv(csv_dir + "/scan_" + name + ".csv", ef->sample_points, ef->sample_t_s,
                     ef->sample_left_m, ef->sample_right_m);
    }
  }
  std::printf(
      "\nRoad-edge lateral error (m), detected - true (paper: 0.06 +- 0.31 grassed, "
      "0.10 +- 0.16 curbed)\n");
  std::printf("  grassed: %.3f +- %.3f over %zu edges in %zu scans\n", g.mean, g.sd, g.n,
              grass.scans);
  std::printf("  curbed:  %.3f +- %.3f over %zu edges in %zu scans\n", c.mean, c.sd, c.n,
              curb.scans);
  std::printf("  target |mean| <= 0.05, sd <= 0.10\n");

  std::vector<double> scan_us = grass.scan_us;
  scan_us.insert(scan_us.end(), curb.scan_us.begin(), curb.scan_us.end());
  const double step_p99 = percentile(nav.step_us, 0.99);
  const double scan_p99 = percentile(scan_us, 0.99);
  std::printf(
      "\nCompute: the whole cycle step (ESKF on the period's samples, lidar, control) p50 %.2f "
      "us, p99 %.2f us; steps that processed a scan (road edges + objects as well) p50 %.1f us, "
      "p99 %.1f us (target <= 1000: 10 %% of the 10 ms period)\n",
      percentile(nav.step_us, 0.5), step_p99, percentile(scan_us, 0.5), scan_p99);
  // The paper's IMU "mean deviation" (2.6 deg) and GPS "mean deviation from the average
  // position" (1.5 m over 40 min) are the same statistics of the simulated sensors here: a
  // check that the simulator's noise is the paper's.
  const double imu_rms = rms_over(nav.imu, 0, kSpeedBins);
  print_summary({
      {"heading RMS >= 2 m/s (deg)", format("%.2f", moving), "<= 1.0",
       "Figure 2 bars only; its IMU 2.6 mean dev. (sim IMU RMS " + format("%.2f)", imu_rms)},
      {"heading RMS at standstill (deg)", format("%.2f", standstill), "<= 2.0",
       "= IMU at rest (no GPS weight < 0.25 m/s): 2.6"},
      {"raw GPS mean deviation from mean (m)", format("%.2f", raw_mean_dev),
       format("(this %.0f s run)", nav_s - 20), "1.5 over 40 min (tests/sim checks 40 min)"},
      {"position HF RMS, ours / raw GPS", format("%.3f", hf_ratio), "<= 0.2",
       "Figure 13: \"substantially smoother\", no number"},
      {"position total RMS / GPS bias RMS", format("%.3f", total_over_bias), "<= 1.1", "none"},
      {"road edge grassed, mean +- sd (m)", format("%.3f +- %.3f", g.mean, g.sd),
       "|m| <= 0.05, sd <= 0.10", "0.06 +- 0.31"},
      {"road edge curbed, mean +- sd (m)", format("%.3f +- %.3f", c.mean, c.sd),
       "|m| <= 0.05, sd <= 0.10", "0.10 +- 0.16"},
      {"cycle step p99 (us)", format("%.1f", step_p99), "<= 1000", "none (\"low loading\")"},
      {"cycle step with a scan p99 (us)", format("%.1f", scan_p99), "<= 1000", "none"},
  });
  if (json) {
    // In the order (nlohmann::json would sort the keys).
    nlohmann::ordered_json j = {
        {"heading_rms_deg_moving", moving}, {"heading_rms_deg_standstill", standstill},
        {"pos_hf_rms_ratio", hf_ratio},     {"pos_total_rms_over_bias_rms", total_over_bias},
        {"edge_grass_mean_m", g.mean},      {"edge_grass_sd_m", g.sd},
        {"edge_curb_mean_m", c.mean},       {"edge_curb_sd_m", c.sd},
        {"cycle_step_us_p99", step_p99},    {"scan_cycle_step_us_p99", scan_p99}};
    // The terms behind those figures, all from simulated time (tests/golden compares them).
    nlohmann::ordered_json by_speed = nlohmann::ordered_json::object();
    for (std::size_t b = 0; b < kSpeedBins; ++b) {
      by_speed[format("from_%.0f_cmps", kSpeedBinEdges[b] * 100)] = {
          {"gps_course", nav.gps_course.rms(b)},
          {"imu", nav.imu.rms(b)},
          {"paper", nav.paper.rms(b)},
          {"ours", nav.ours.rms(b)},
          {"samples", nav.ours.n[b]}};
    }
    j["terms"] = {
        {"heading_rms_deg_by_speed", by_speed},
        {"imu_heading_rms_deg", imu_rms},
        {"raw_gps_mean_dev_m", raw_mean_dev},
        {"gps_bias_rms_m", bias_rms},
        {"pos_total_rms_m",
         {{"raw", raw.total_rms}, {"paper", pap.total_rms}, {"ours", our.total_rms}}},
        {"pos_hf_rms_m", {{"raw", raw.hf_rms}, {"paper", pap.hf_rms}, {"ours", our.hf_rms}}},
        {"edge_grass", {{"edges", g.n}, {"scans", grass.scans}, {"hidden", grass.hidden}}},
        {"edge_curb", {{"edges", c.n}, {"scans", curb.scans}, {"hidden", curb.hidden}}}};
    std::printf("%s\n", j.dump().c_str());
  }
  return 0;
}

}  // namespace fsae::bench

int main(int argc, char** argv) {
  try {
    return fsae::bench::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-bench-estimation: %s\n", e.what());
    return 1;
  }
}
