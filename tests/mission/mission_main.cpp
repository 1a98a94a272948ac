// fsae-mission: the mission end to end, as processes (issue 13 item 9). Behind scripts/mission.
//   fsae-mission [--scenario F] [--laps N] [--quick] [--json FILE] [--allow-missing] ...
// Starts fsae-sim, fsae-watchdog, fsae-control and fsae-basestation on one generated set of
// settings, records a lap with the simulated driver, drives it autonomously, presses STOP,
// kills each process during a lap, and prints the figures from the simulator's truth and the
// GPIO bank against issue 13's targets. Exit 0 only when every target is met (with
// --allow-missing: every target whose step ran; the steps that could not run are still named).
#include <toml++/toml.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/scenario/scenario.hpp"
#include "tests/mission/mission.hpp"
#include "tests/support/relaxed_timeouts.hpp"

namespace {

using namespace fsae;
using namespace fsae::mission;

struct LoopConfig {
  double rate_hz = 100;
  std::int64_t priority = 80, cpu = -1;
};

// fsae-control's effective [loop] (its --print-config is valid TOML), so cyclictest runs at
// the loop's own period, priority and CPU.
LoopConfig control_loop_config(const Binaries& b, const std::filesystem::path& dir,
                               const std::string& control_config) {
  const std::string out = (dir / "control-config.toml").string();
  std::vector<std::string> cmd = {b.control, "--print-config"};
  if (!control_config.empty()) cmd.insert(cmd.end(), {"--config", control_config});
  safety::test::Child c = safety::test::spawn(cmd, out);
  if (c.wait_exit() != 0)
    throw std::runtime_error("fsae-control --print-config failed (" + out + ")");
  const toml::table t = toml::parse_file(out);
  LoopConfig l;
  l.rate_hz = t["loop"]["rate_hz"].value_or(l.rate_hz);
  l.priority = t["loop"]["fifo_priority"].value_or(l.priority);
  l.cpu = t["loop"]["cpu"].value_or(l.cpu);
  return l;
}

// fsae-bench-drive on the same scenario and seed, in-process (its --quick runs the scenario it
// finds as DIR/paper-loop.toml, so the mission's scenario is offered under that name).
safety::test::Child start_bench(const Binaries& b, const RunSettings& s, const std::string& out) {
  const auto dir = s.run_dir / "bench-scenarios";
  std::filesystem::create_directories(dir);
  std::filesystem::create_symlink(s.scenario, dir / "paper-loop.toml");
  std::vector<std::string> cmd = {"/usr/bin/nice", "-n",     "19",          b.bench_drive,
                                  "--quick",       "--json", "--scenarios", dir.string()};
  // The same speed rule and gains as fsae-control's (the overlay's keys are [control.*]).
  if (!s.control_config.empty()) cmd.insert(cmd.end(), {"--config", s.control_config});
  return safety::test::spawn(cmd, out);
}

double bench_figure(safety::test::Child& bench, const std::string& out, Report& report) {
  const int rc = bench.wait_exit();
  std::ifstream in(out);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty() && line.front() == '{') last = line;
  }
  try {
    if (rc != 0 || last.empty())
      throw std::runtime_error("exit " + std::to_string(rc) + ", see " + out);
    return nlohmann::json::parse(last).at("xtrack_rms_true_m_consumer").get<double>();
  } catch (const std::exception& e) {
    report.not_run.push_back(std::string("in-process benchmark figure: ") + e.what());
    return NAN;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fsae-mission: the mission end to end, as processes"};
  std::string scenario_file = "config/scenarios/paper-loop.toml", json_file, run_root = "runs";
  std::string bin_dir = std::filesystem::read_symlink("/proc/self/exe").parent_path().string();
  MissionOptions o;
  bool allow_missing = false, no_inprocess = false;
  int laps = -1, presses = -1;
  app.add_option("--scenario", scenario_file, "Scenario TOML")->check(CLI::ExistingFile);
  app.add_option("--laps", laps, "Autonomous laps (default 2; --quick 2)")
      ->check(CLI::Range(1, 50));
  app.add_flag("--quick", o.quick,
               "At most 3 minutes: one recorded lap, two autonomous, STOP, kills");
  app.add_option("--json", json_file, "Write the figures here");
  app.add_option("--run-root", run_root, "Where the run directory is made");
  app.add_option("--bin-dir", bin_dir, "Folder of fsae-sim, fsae-watchdog, ... (default: ours)");
  app.add_option("--record-speed", o.record_speed_mps, "Simulated driver's speed (m/s)")
      ->check(CLI::Range(1.0, 20.0));
  app.add_option("--stop-presses", presses, "STOP presses in all (default 20; --quick 1)")
      ->check(CLI::Range(1, 500));
  app.add_flag("--allow-missing", allow_missing,
               "Exit 0 when every target that could be measured is met (the CTest's mode while "
               "pieces of issue 13 are still landing)");
  app.add_flag("--no-inprocess", no_inprocess, "Skip the in-process benchmark (no lap ratio)");
  app.add_flag("--functional", o.functional,
               "Judge only what the car did (steps, laps, stops and kills at rest, replays "
               "identical); timed targets are printed, not judged (the CTest's mode)");
  bool race = false;
  std::string control_config;
  app.add_flag("--race", race,
               "At race pace: fsae-control (and the in-process benchmark) run with "
               "config/race.toml, the grip speed rule, and the base link with "
               "config/race-watchdog.toml and config/race-basestation.toml (docs/mission.md)");
  app.add_option("--control-config", control_config,
                 "fsae-control's --config overlay (--race: config/race.toml)")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  if (race && control_config.empty()) control_config = "config/race.toml";
  if (!control_config.empty()) {
    if (!std::filesystem::is_regular_file(control_config)) {
      std::fprintf(stderr, "fsae-mission: no control config '%s' (run from the repository)\n",
                   control_config.c_str());
      return 2;
    }
    control_config = std::filesystem::absolute(control_config).string();
  }
  o.laps = laps > 0 ? laps : 2;
  o.stop_presses = presses > 0 ? presses : (o.quick ? 1 : 20);
  const Binaries bins{bin_dir + "/fsae-sim", bin_dir + "/fsae-watchdog",
                      bin_dir + "/fsae-basestation", bin_dir + "/fsae-control",
                      bin_dir + "/fsae-bench-drive"};
  std::signal(SIGPIPE, SIG_IGN);  // a base station that died must not kill us at the next key
  try {
    const sim::Scenario scenario = sim::load_scenario(scenario_file);
    RunSettings s = make_run_settings(run_root, scenario_file);
    s.control_config = control_config;
    if (race) {
      // A faster car must notice a dead base station sooner (why: config/race-watchdog.toml).
      s.watchdog_config = std::filesystem::absolute("config/race-watchdog.toml").string();
      s.basestation_config = std::filesystem::absolute("config/race-basestation.toml").string();
    }
    if (o.functional) {
      // The functional run judges what the car does, not the machine: the watchdog's control
      // timeout, the simulated hardware watchdog and the read-back debounce relaxed, from the
      // whole-car tests' one source (why: tests/support/relaxed_timeouts.json); the timeouts
      // themselves are proven by scripts/fault-inject and judged by the full mission.
      for (std::string& set : fsae::test::relaxed_timeout_sets("fsae-watchdog"))
        s.watchdog_sets.push_back(std::move(set));
      for (std::string& set : fsae::test::relaxed_timeout_sets("fsae-sim"))
        s.sim_sets.push_back(std::move(set));
    }
    Report report;
    report.run_dir = s.run_dir.string();
    report.quick = o.quick;
    report.control_config = control_config;
    report.functional = o.functional;
    for (const std::string& set : s.watchdog_sets)
      std::printf("mission: fsae-watchdog --set %s\n", set.c_str());
    if (race)
      std::printf("mission: fsae-watchdog --config %s, fsae-basestation --config %s\n",
                  s.watchdog_config.c_str(), s.basestation_config.c_str());
    std::printf("mission: run %s, scenario %s (%.0f m lap), %d autonomous laps%s\n",
                s.run_dir.c_str(), scenario.name.c_str(), scenario.track.length_m(), o.laps,
                o.quick ? ", quick" : "");
    if (!control_config.empty())
      std::printf("mission: fsae-control --config %s\n", control_config.c_str());
    const std::string bench_out = (s.run_dir / "bench-drive.out").string();
    safety::test::Child bench;
    if (!no_inprocess) bench = start_bench(bins, s, bench_out);
    const LoopConfig loop = control_loop_config(bins, s.run_dir, s.control_config);
    const std::string cyc_hist = (s.run_dir / "cyclictest.hist").string();
    {
      CarRig rig(bins, s);
      std::printf("mission: processes up (fsae-control %s); brake watched on line %s\n",
                  rig.control_is_whole_job() ? "whole job" : "--loop-only",
                  rig.brake().line_name().c_str());
      std::vector<std::string> cyc = {"/usr/bin/cyclictest",
                                      "-m",
                                      "-q",
                                      "-t1",
                                      "-p",
                                      std::to_string(loop.priority),
                                      "-i",
                                      std::to_string(std::lround(1e6 / loop.rate_hz)),
                                      "-h",
                                      "20000",
                                      "--histfile=" + cyc_hist};
      if (loop.cpu >= 0) cyc.insert(cyc.begin() + 1, {"-a", std::to_string(loop.cpu)});
      safety::test::Child cyclictest =
          safety::test::spawn(cyc, (s.run_dir / "cyclictest.log").string());
      Mission m(rig, report, o, scenario);
      m.record();
      m.autonomous();
      m.stop_during_lap();
      m.stops_at_rest(o.stop_presses - 1);
      m.kills();
      cyclictest.signal(SIGINT);
      (void)cyclictest.wait_exit();
      if (!rig.stop_control_for_report())
        report.not_run.push_back("fsae-control did not exit on SIGTERM");
      m.loop_figures(cyc_hist, (s.run_dir / "control-report.json").string(),
                     (s.run_dir / "control-wake-histogram.txt").string());
    }
    const double inprocess = no_inprocess ? NAN : bench_figure(bench, bench_out, report);
    report.xtrack_rms_m_inprocess = inprocess;
    for (LapFigures& l : report.laps) {
      if (l.against == "recorded path") l.xtrack_rms_m_inprocess = inprocess;
    }
    progress("replaying every run directory of fsae-control's");
    report.replays = replay_runs(bin_dir + "/fsae-replay", control_run_root(s), s.run_dir);
    report.print_table();
    if (!json_file.empty()) std::ofstream(json_file) << report.to_json().dump(2) << "\n";
    std::ofstream(s.run_dir / "mission.json") << report.to_json().dump(2) << "\n";
    const bool ok = allow_missing ? report.all_measured_met() : report.all_met();
    const char* met = report.all_met() ? (o.functional ? "every untimed target met (functional run)"
                                                       : "every target met")
                                       : "every measured target met (steps not run are listed)";
    std::printf("\nmission: %s\n", ok ? met : "FAILED: targets missed");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-mission: %s\n", e.what());
    return 2;
  }
}
