#pragma once
// The mission's figures, its targets (issue 13's list, written again here) and its outputs:
// the table printed at the end and the --json file. A step that could not run is kept with
// its reason and counts as a missed target, never as a pass.

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/vehicle/vehicle_params.hpp"
#include "tests/mission/replays.hpp"

namespace fsae::mission {

struct Percentiles {
  double p50 = NAN, p99 = NAN, max = NAN;
};
// Nearest rank, as the fault-injection bench computes them.
[[nodiscard]] Percentiles percentiles(std::vector<double> v);

// Full-brake stopping distance from speed_mps with the simulator's declared vehicle: the
// hydraulic lag costs about speed * brake_lag_s (a first-order lag reaches the full force
// that much later than a step would), then the deceleration is the full brake force over the
// mass, capped by the tyres at friction_coefficient * g. Drag and rolling resistance are left
// out (they only shorten it).
[[nodiscard]] double braking_distance_m(const sim::VehicleParams& v, double speed_mps);
inline constexpr double kKillMarginM = 2.0;  // issue 13: braking distance + 2 m

struct LapFigures {
  double xtrack_rms_m = NAN, xtrack_max_m = NAN, xtrack_rms_m_inprocess = NAN, lap_s = NAN;
  // "recorded path" (the true path driven while recording, the benchmark's reference) or
  // "centre line" (the stand-in map's; not comparable with the benchmark).
  std::string against = "recorded path";
};
struct StopFigures {
  std::vector<double> to_brake_ms;  // every press
  double to_standstill_s = NAN, distance_m = NAN, speed_mps = NAN;
  double limit_m = NAN;  // braking distance from speed_mps (the speed at the press) + 2 m
  std::string trip, expected_trip;  // what tripped, and what should have (trips.hpp)
};
struct KillFigures {
  std::string process;
  double speed_mps = NAN, distance_m = NAN, limit_m = NAN, to_standstill_s = NAN;
  bool stopped = false;
  std::string trip, expected_trip;  // what tripped, and what should have (trips.hpp)
  std::string note;
};
struct LoopFigures {
  double wake_p99_us = NAN, cyclictest_p99_us = NAN, compute_p99_us = NAN, period_us = NAN;
  double deadline_misses = NAN, heap_calls = NAN, page_faults = NAN;
  std::string job;  // "whole job" or "loop-only"
  Percentiles release_to_write, imu_to_write;
};

struct Report {
  std::string run_dir;
  bool quick = false;
  // fsae-control's config overlay (--race: config/race.toml), empty for the defaults.
  std::string control_config;
  // The CTest's mode: only what the car did is judged (every step ran, every lap finished,
  // every stop and kill ended at rest, every replay bit-identical); the timed targets are
  // printed, not judged, as a loaded CI machine moves them (the benchmark run judges them).
  bool functional = false;
  double xtrack_rms_m_inprocess = NAN;  // fsae-bench-drive, same scenario and seed
  std::vector<LapFigures> laps;
  StopFigures stop;
  std::vector<KillFigures> kills;
  LoopFigures loop;
  std::vector<ReplayFigures> replays;
  std::vector<std::string> not_run;  // "step: why"
  std::vector<std::string> progress_notes;

  // Each target, its figure and whether it is met; printed as the table's last block.
  struct Check {
    std::string what;
    bool met;
    bool measured;       // false: a figure it needs is missing (its step did not run)
    bool timed = false;  // a time, rate or distance (judged unless functional)
  };
  [[nodiscard]] std::vector<Check> checks() const;
  // Every check is met (in functional mode: every untimed one).
  [[nodiscard]] bool all_met() const;
  // Every check that has its figures is met (the steps that did not run aside).
  [[nodiscard]] bool all_measured_met() const;
  void print_table() const;
  [[nodiscard]] nlohmann::json to_json() const;
};

}  // namespace fsae::mission
