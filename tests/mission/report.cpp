#include "tests/mission/report.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace fsae::mission {
namespace {

constexpr double kGravityMps2 = 9.80665;
// Issue 13's targets, stated again independently of the code that is measured.
constexpr double kXtrackRatio = 1.1;          // RMS <= 1.1 x the in-process benchmark
constexpr double kJitterRatio = 1.1;          // wake p99 <= 1.1 x cyclictest
constexpr double kComputeShare = 0.10;        // compute p99 <= 10 % of the period
constexpr double kReleaseToWriteUs = 1000;    // p99 <= 1 ms
constexpr double kStopToBrakeMs = 20;         // p99 <= 20 ms ...
constexpr std::size_t kStopPressesFull = 20;  // ... over >= 20 presses (full run)
constexpr double kReplaySpeedup = 20;         // replay >= 20 x real time, 100 % identical

nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}
template <class... D>
bool finite(D... v) {
  return (std::isfinite(v) && ...);
}
nlohmann::json pct_json(const Percentiles& p) {
  return {{"p50", num(p.p50)}, {"p99", num(p.p99)}, {"max", num(p.max)}};
}

}  // namespace

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
    return v[std::min(rank > 0 ? rank - 1 : 0, v.size() - 1)];
  };
  p.p50 = at(0.5);
  p.p99 = at(0.99);
  p.max = v.back();
  return p;
}

double braking_distance_m(const sim::VehicleParams& v, double speed_mps) {
  const double decel =
      std::min(v.brake_force_max_n / v.mass_kg, v.friction_coefficient * kGravityMps2);
  return speed_mps * v.brake_lag_s + speed_mps * speed_mps / (2.0 * decel);
}

std::vector<Report::Check> Report::checks() const {
  std::vector<Check> c;
  char buf[200];
  for (std::size_t i = 0; i < laps.size(); ++i) {
    const LapFigures& l = laps[i];
    std::snprintf(buf, sizeof buf, "lap %zu: cross-track RMS %.3f m <= %.1f x in-process %.3f m",
                  i + 1, l.xtrack_rms_m, kXtrackRatio, l.xtrack_rms_m_inprocess);
    c.push_back({buf, l.xtrack_rms_m <= kXtrackRatio * l.xtrack_rms_m_inprocess,
                 finite(l.xtrack_rms_m, l.xtrack_rms_m_inprocess), true});
  }
  const Percentiles stop_p = percentiles(stop.to_brake_ms);
  const std::size_t presses_needed = quick ? 1 : kStopPressesFull;
  std::snprintf(buf, sizeof buf, "STOP -> brake p99 %.2f ms <= %.0f ms over %zu presses (>= %zu)",
                stop_p.p99, kStopToBrakeMs, stop.to_brake_ms.size(), presses_needed);
  c.push_back({buf, stop_p.p99 <= kStopToBrakeMs && stop.to_brake_ms.size() >= presses_needed,
               finite(stop_p.p99), true});
  std::snprintf(buf, sizeof buf, "STOP during a lap: at rest (%.2f s, %.2f m from %.2f m/s)",
                stop.to_standstill_s, stop.distance_m, stop.speed_mps);
  c.push_back({buf, std::isfinite(stop.to_standstill_s), finite(stop.speed_mps)});
  std::snprintf(buf, sizeof buf, "STOP during a lap at %.2f m/s: stopped in %.2f m <= %.2f m",
                stop.speed_mps, stop.distance_m, stop.limit_m);
  c.push_back({buf, stop.distance_m <= stop.limit_m, finite(stop.speed_mps), true});
  if (!stop.expected_trip.empty()) {
    std::snprintf(buf, sizeof buf, "STOP during a lap: tripped by %s (expected %s)",
                  stop.trip.c_str(), stop.expected_trip.c_str());
    c.push_back({buf, stop.trip == stop.expected_trip, finite(stop.speed_mps)});
  }
  for (const KillFigures& k : kills) {
    std::snprintf(buf, sizeof buf, "kill %s at %.2f m/s: at rest", k.process.c_str(), k.speed_mps);
    c.push_back({buf, k.stopped, finite(k.speed_mps)});
    std::snprintf(buf, sizeof buf, "kill %s at %.2f m/s: stopped in %.2f m <= %.2f m",
                  k.process.c_str(), k.speed_mps, k.distance_m, k.limit_m);
    c.push_back({buf, k.stopped && k.distance_m <= k.limit_m, finite(k.speed_mps), true});
    if (k.expected_trip.empty()) continue;
    std::snprintf(buf, sizeof buf, "kill %s: tripped by %s (expected %s)", k.process.c_str(),
                  k.trip.c_str(), k.expected_trip.c_str());
    c.push_back({buf, k.trip == k.expected_trip, finite(k.speed_mps)});
  }
  // The loop's targets hold for the whole job; the loop-only stand-in's figures are printed,
  // not judged.
  const bool whole_job = loop.job == "whole job";
  std::snprintf(buf, sizeof buf, "loop (%s): wake p99 %.0f us <= %.1f x cyclictest %.0f us",
                loop.job.c_str(), loop.wake_p99_us, kJitterRatio, loop.cyclictest_p99_us);
  c.push_back({buf, loop.wake_p99_us <= kJitterRatio * loop.cyclictest_p99_us,
               whole_job && finite(loop.wake_p99_us, loop.cyclictest_p99_us), true});
  std::snprintf(buf, sizeof buf, "loop: compute p99 %.1f us <= 10 %% of %.0f us",
                loop.compute_p99_us, loop.period_us);
  c.push_back({buf, loop.compute_p99_us <= kComputeShare * loop.period_us,
               whole_job && finite(loop.compute_p99_us, loop.period_us), true});
  std::snprintf(buf, sizeof buf, "loop: heap calls %.0f and page faults %.0f after warm-up == 0",
                loop.heap_calls, loop.page_faults);
  c.push_back({buf, loop.heap_calls == 0 && loop.page_faults == 0,
               whole_job && finite(loop.heap_calls, loop.page_faults), true});
  std::snprintf(buf, sizeof buf, "release -> written p99 %.0f us <= %.0f us",
                loop.release_to_write.p99, kReleaseToWriteUs);
  c.push_back({buf, loop.release_to_write.p99 <= kReleaseToWriteUs,
               finite(loop.release_to_write.p99), true});
  std::snprintf(buf, sizeof buf, "IMU -> written p99 %.0f us <= period + 1 ms (%.0f us)",
                loop.imu_to_write.p99, loop.period_us + 1000);
  c.push_back({buf, loop.imu_to_write.p99 <= loop.period_us + 1000,
               finite(loop.imu_to_write.p99, loop.period_us), true});
  for (const ReplayFigures& r : replays) {
    const std::string name = std::filesystem::path(r.run_dir).filename().string() +
                             (r.summary_present ? "" : " (killed)");
    std::snprintf(buf, sizeof buf, "replay %s: %.0f of %.0f cycles bit-identical%s%s", name.c_str(),
                  r.matched, r.cycles, r.error.empty() ? "" : ": ", r.error.substr(0, 120).c_str());
    c.push_back({buf, r.identical && r.cycles > 0 && r.matched == r.cycles, true});
    std::snprintf(buf, sizeof buf, "replay %s: %.0f x real time >= %.0f x", name.c_str(), r.speedup,
                  kReplaySpeedup);
    c.push_back({buf, r.speedup >= kReplaySpeedup, r.identical, true});
  }
  if (replays.empty())
    c.push_back({"replay: no run directory of fsae-control's to replay", false, false});
  for (const std::string& n : not_run) c.push_back({"not run: " + n, false, false});
  return c;
}

bool Report::all_measured_met() const {
  const auto c = checks();
  return std::all_of(c.begin(), c.end(), [&](const Check& x) {
    return x.met || !x.measured || (functional && x.timed);
  });
}

bool Report::all_met() const {
  const auto c = checks();
  return std::all_of(c.begin(), c.end(),
                     [&](const Check& x) { return x.met || (functional && x.timed); });
}

void Report::print_table() const {
  std::printf("\n== mission figures (from the simulator's truth and the GPIO bank), run %s%s%s\n",
              run_dir.c_str(), control_config.empty() ? "" : ", fsae-control --config ",
              control_config.c_str());
  std::printf("%-5s %10s %10s %14s %8s  %s\n", "lap", "xt_rms_m", "xt_max_m", "xt_rms_inproc",
              "lap_s", "against");
  for (std::size_t i = 0; i < laps.size(); ++i) {
    const LapFigures& l = laps[i];
    std::printf("%-5zu %10.3f %10.3f %14.3f %8.2f  %s\n", i + 1, l.xtrack_rms_m, l.xtrack_max_m,
                l.xtrack_rms_m_inprocess, l.lap_s, l.against.c_str());
  }
  std::printf(
      "in-process benchmark (fsae-bench-drive --quick, same scenario and seed): "
      "cross-track RMS %.3f m\n",
      xtrack_rms_m_inprocess);
  const Percentiles s = percentiles(stop.to_brake_ms);
  std::printf(
      "\nSTOP -> brake (%zu presses): p50 %.2f  p99 %.2f  max %.2f ms; during a lap at %.2f m/s: "
      "standstill after %.2f s and %.2f m (limit %.2f m), tripped by %s\n",
      stop.to_brake_ms.size(), s.p50, s.p99, s.max, stop.speed_mps, stop.to_standstill_s,
      stop.distance_m, stop.limit_m, stop.trip.c_str());
  std::printf("\n%-18s %9s %8s %11s %9s %13s %-18s  %s\n", "killed", "speed_mps", "stopped",
              "distance_m", "limit_m", "standstill_s", "tripped_by", "note");
  for (const KillFigures& k : kills) {
    std::printf("%-18s %9.2f %8s %11.2f %9.2f %13.2f %-18s  %s\n", k.process.c_str(), k.speed_mps,
                k.stopped ? "yes" : "NO", k.distance_m, k.limit_m, k.to_standstill_s,
                k.trip.c_str(), k.note.c_str());
  }
  std::printf(
      "limit = braking distance + 2 m; braking distance = v * brake_lag_s + v^2 / (2 * "
      "min(brake_force_max_n / mass_kg, friction_coefficient * g)), from the scenario's "
      "[vehicle.dynamics]\n");
  std::printf(
      "\nloop (%s): wake p99 %.0f us, cyclictest p99 %.0f us (same run, same priority), compute "
      "p99 %.1f us of %.0f us, deadline misses %.0f, heap calls %.0f, page faults %.0f\n",
      loop.job.c_str(), loop.wake_p99_us, loop.cyclictest_p99_us, loop.compute_p99_us,
      loop.period_us, loop.deadline_misses, loop.heap_calls, loop.page_faults);
  std::printf(
      "latency (us): release -> written p50 %.0f p99 %.0f max %.0f; IMU -> written p50 %.0f "
      "p99 %.0f max %.0f\n",
      loop.release_to_write.p50, loop.release_to_write.p99, loop.release_to_write.max,
      loop.imu_to_write.p50, loop.imu_to_write.p99, loop.imu_to_write.max);
  std::printf("\nreplay (fsae-replay, every run directory of fsae-control's):\n");
  for (const ReplayFigures& r : replays) {
    std::printf("  %s%s: %.0f/%.0f cycles identical, %.1f s run in %.0f x real time, %.1f MB/min\n",
                r.run_dir.c_str(), r.summary_present ? "" : " (killed: no summary)", r.matched,
                r.cycles, r.run_s, r.speedup, r.mb_per_min);
  }
  if (!progress_notes.empty()) {
    std::printf("\nnotes (what happened on the way, each said as it happened):\n");
    for (const std::string& n : progress_notes) std::printf("  %s\n", n.c_str());
  }
  std::printf("\n== targets%s\n",
              functional ? " (functional run: timed targets shown, not judged)" : "");
  for (const Check& c : checks()) {
    const char* mark = c.met                   ? "met"
                       : !c.measured           ? "----"
                       : functional && c.timed ? "info"
                                               : "MISS";
    std::printf("  %-4s %s\n", mark, c.what.c_str());
  }
}

nlohmann::json Report::to_json() const {
  nlohmann::json j;
  j["run_dir"] = run_dir;
  j["quick"] = quick;
  j["control_config"] = control_config;
  j["xtrack_rms_m_inprocess"] = num(xtrack_rms_m_inprocess);
  j["laps"] = nlohmann::json::array();
  for (const LapFigures& l : laps) {
    j["laps"].push_back({{"xtrack_rms_m", num(l.xtrack_rms_m)},
                         {"xtrack_max_m", num(l.xtrack_max_m)},
                         {"xtrack_rms_m_inprocess", num(l.xtrack_rms_m_inprocess)},
                         {"lap_s", num(l.lap_s)},
                         {"against", l.against}});
  }
  const Percentiles s = percentiles(stop.to_brake_ms);
  j["stop"] = {{"presses", stop.to_brake_ms.size()},
               {"to_brake_ms_p50", num(s.p50)},
               {"to_brake_ms_p99", num(s.p99)},
               {"to_brake_ms_max", num(s.max)},
               {"speed_mps", num(stop.speed_mps)},
               {"to_standstill_s", num(stop.to_standstill_s)},
               {"distance_m", num(stop.distance_m)},
               {"limit_m", num(stop.limit_m)},
               {"trip", stop.trip},
               {"expected_trip", stop.expected_trip}};
  j["kills"] = nlohmann::json::array();
  for (const KillFigures& k : kills) {
    j["kills"].push_back({{"process", k.process},
                          {"speed_mps", num(k.speed_mps)},
                          {"stopped", k.stopped},
                          {"distance_m", num(k.distance_m)},
                          {"limit_m", num(k.limit_m)},
                          {"to_standstill_s", num(k.to_standstill_s)},
                          {"trip", k.trip},
                          {"expected_trip", k.expected_trip},
                          {"note", k.note}});
  }
  j["loop"] = {{"job", loop.job},
               {"wake_p99_us", num(loop.wake_p99_us)},
               {"cyclictest_p99_us", num(loop.cyclictest_p99_us)},
               {"compute_p99_us", num(loop.compute_p99_us)},
               {"period_us", num(loop.period_us)},
               {"deadline_misses", num(loop.deadline_misses)},
               {"heap_calls", num(loop.heap_calls)},
               {"page_faults", num(loop.page_faults)}};
  j["latency_us"] = {{"release_to_write", pct_json(loop.release_to_write)},
                     {"imu_to_write", pct_json(loop.imu_to_write)}};
  j["replay"] = nlohmann::json::array();
  for (const ReplayFigures& r : replays) {
    j["replay"].push_back({{"run_dir", r.run_dir},
                           {"identical", r.identical},
                           {"cycles", r.cycles},
                           {"matched", r.matched},
                           {"speedup", r.speedup},
                           {"run_s", r.run_s},
                           {"killed", !r.summary_present},
                           {"mb_per_min", r.mb_per_min},
                           {"error", r.error}});
  }
  j["functional"] = functional;
  j["notes"] = progress_notes;
  j["not_run"] = not_run;
  j["targets"] = nlohmann::json::array();
  for (const Check& c : checks())
    j["targets"].push_back({{"what", c.what}, {"met", c.met}, {"measured", c.measured}});
  j["all_met"] = all_met();
  return j;
}

}  // namespace fsae::mission
