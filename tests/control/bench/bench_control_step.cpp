// fsae-bench-control-step: compute time of one control step (issue 7 target: p99 <= 20 us),
// measured while the step drives a kinematic car round a recorded lap with the bound's worst
// case of 1024 fence posts to scan. Each controller is timed in the same run as an empty timed
// region, the clock's own cost, which is the baseline the ratios are against. It also prints
// each controller's cross-track error to the true line (kinematic car, optional white noise on
// the estimated position): a first comparison of the two, not the simulator drive of issue 7.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include "config/cli.hpp"
#include "control/control_params.hpp"
#include "control/control_step.hpp"
#include "tests/control/kinematic_car.hpp"
#include "tests/control/track.hpp"

namespace {

using namespace fsae::control;
using Clock = std::chrono::steady_clock;

struct Figures {
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
  double xtrack_rms_m = 0.0;  // true car to the track line, sampled outside the timed region
  double xtrack_max_m = 0.0;
};

Figures summarise(std::vector<double>& us) {
  std::sort(us.begin(), us.end());
  auto at = [&](double q) {
    return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))];
  };
  return {at(0.50), at(0.99), us.back()};
}

// Times `steps` control steps of a drive; the car laps the closed track indefinitely.
// The estimate handed to the step is the true position plus white noise of `noise_m` per axis.
Figures time_steps(const ControlConfig& c, const PreparedMap& pm, std::size_t steps,
                   bool empty_region, const std::vector<map::EnuPoint>& line, double noise_m) {
  test::KinematicCar car;
  ControlState s;
  std::vector<double> us;
  us.reserve(steps);
  volatile double sink = 0.0;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, noise_m > 0.0 ? noise_m : 1.0);
  double sum2 = 0.0;
  double worst = 0.0;
  std::size_t samples = 0;
  for (std::size_t k = 1; k <= steps; ++k) {
    ControlInput in;
    in.now_ns = static_cast<std::int64_t>(k) * 10'000'000;
    map::EnuPoint seen = car.position();
    if (noise_m > 0.0) {
      seen.east_m += noise(rng);
      seen.north_m += noise(rng);
    }
    in.estimate = {in.now_ns, seen, car.heading_rad, car.speed_mps, false};
    in.sensors = {false, false, false};
    in.gate.driving_allowed = true;
    in.engage = true;
    ControlOutput out;
    const auto t0 = Clock::now();
    if (!empty_region) out = control_step(c, pm, s, in);
    const auto t1 = Clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    if (empty_region) continue;
    sink = sink + out.command.steering;
    car.step(out.command.steering, out.command.throttle, out.command.brake, 0.01);
    if (k > 500 && k % 10 == 0) {  // after the start, every 0.1 s of car time
      const double e = test::distance_to_line(line, car.position());
      sum2 += e * e;
      worst = std::max(worst, e);
      ++samples;
    }
  }
  Figures f = summarise(us);
  if (samples > 0) {
    f.xtrack_rms_m = std::sqrt(sum2 / static_cast<double>(samples));
    f.xtrack_max_m = worst;
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Control-step compute time: p50/p99 per lateral controller"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  std::size_t steps = 200'000;
  bool quick = false;
  double noise_m = 0.0;
  std::string json_path;
  app.add_option("--steps", steps, "Control steps timed per controller (10 ms apart in car time)")
      ->check(CLI::Range(std::size_t{1000}, std::size_t{100'000'000}));
  app.add_flag("--quick", quick, "20000 steps per controller");
  app.add_option("--position-noise-m", noise_m, "White noise on the estimated position, per axis")
      ->check(CLI::Range(0.0, 5.0));
  app.add_option("--json", json_path, "Also write the summary line to this file");
  CLI11_PARSE(app, argc, argv);
  if (quick) steps = 20'000;

  ControlParams params;
  fsae::config::Loader loader;
  bind_control_params(loader, params);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const fsae::config::ConfigError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  ControlConfig config;
  // make_control_config designs the LQR's gain table (off the loop): timed as prepare_map is.
  const auto d0 = Clock::now();
  if (const auto s = make_control_config(params, config); !s.ok()) {
    std::cerr << s.error << "\n";
    return 2;
  }
  const double config_us = std::chrono::duration<double, std::micro>(Clock::now() - d0).count();

  const std::vector<map::EnuPoint> line = test::rounded_rectangle();
  auto m = test::record_route(line);
  m->closed = true;
  // A full set of fence posts, 30 m outside the track: scanned every step, never tripped.
  for (std::size_t i = 0; i < fsae::control::map::kMaxFencePosts; ++i) {
    m->fence_posts[m->fence_count++] = {-30.0 - static_cast<double>(i % 32),
                                        static_cast<double>(i) * 0.1};
  }
  auto pm = std::make_unique<PreparedMap>();
  const auto p0 = Clock::now();
  // The configured speed rule's profile ([control.grip] rule), as the car prepares it.
  if (const map::Status s = prepare_map(*m, config, *pm); !s.ok()) {
    std::fprintf(stderr, "fsae-bench-control-step: %s\n", s.error.c_str());
    return 2;
  }
  const double prepare_us = std::chrono::duration<double, std::micro>(Clock::now() - p0).count();

  const Figures base = time_steps(config, *pm, steps, true, line, 0.0);
  ControlConfig pid = config;
  pid.lateral = LateralController::heading_pid;
  const Figures fp = time_steps(pid, *pm, steps, false, line, noise_m);
  ControlConfig stanley = config;
  stanley.lateral = LateralController::stanley;
  const Figures fs = time_steps(stanley, *pm, steps, false, line, noise_m);
  ControlConfig lqr = config;
  lqr.lateral = LateralController::lqr;
  const Figures fl = time_steps(lqr, *pm, steps, false, line, noise_m);

  std::printf("control step, %zu steps each, %zu waypoints, %zu fence posts\n", steps,
              pm->map.waypoint_count, pm->map.fence_count);
  std::printf("kinematic car, position noise %.2f m per axis\n", noise_m);
  std::printf("%-24s %9s %9s %10s %13s %13s %13s\n", "", "p50 us", "p99 us", "max us",
              "p99/baseline", "xtrack rms m", "xtrack max m");
  std::printf("%-24s %9.3f %9.3f %10.3f %13s\n", "baseline (empty timed)", base.p50_us, base.p99_us,
              base.max_us, "1.0");
  auto row = [&](const char* name, const Figures& f) {
    std::printf("%-24s %9.3f %9.3f %10.3f %13.1f %13.3f %13.3f\n", name, f.p50_us, f.p99_us,
                f.max_us, f.p99_us / std::max(base.p99_us, 1e-3), f.xtrack_rms_m, f.xtrack_max_m);
  };
  row("heading_pid", fp);
  row("stanley", fs);
  row("lqr", fl);
  std::printf(
      "target: p99 <= 20 us; off the loop: prepare_map %.1f us, make_control_config (the LQR's "
      "%zu-speed gain table) %.1f us\n",
      prepare_us, config.lqr.count, config_us);
  const Figures& chosen = config.lateral == LateralController::stanley ? fs
                          : config.lateral == LateralController::lqr   ? fl
                                                                       : fp;
  char summary[720];
  std::snprintf(summary, sizeof summary,
                "{\"control_step_us_p50\":%.3f,\"control_step_us_p99\":%.3f,"
                "\"heading_pid_us_p99\":%.3f,\"stanley_us_p99\":%.3f,\"baseline_us_p99\":%.3f,"
                "\"prepare_map_us\":%.1f,\"steps\":%zu,\"position_noise_m\":%.2f,"
                "\"xtrack_rms_m_heading_pid\":%.3f,\"xtrack_rms_m_stanley\":%.3f,"
                "\"lqr_us_p99\":%.3f,\"lqr_us_max\":%.3f,\"xtrack_rms_m_lqr\":%.3f,"
                "\"control_config_us\":%.1f}",
                chosen.p50_us, chosen.p99_us, fp.p99_us, fs.p99_us, base.p99_us, prepare_us, steps,
                noise_m, fp.xtrack_rms_m, fs.xtrack_rms_m, fl.p99_us, fl.max_us, fl.xtrack_rms_m,
                config_us);
  std::printf("%s\n", summary);
  if (!json_path.empty()) {
    std::ofstream out(json_path);
    out << summary << "\n";
    if (!out) {
      std::cerr << json_path << ": cannot write\n";
      return 1;
    }
  }
  return 0;
}
