#include "tests/mission/mission.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "rt/clock.hpp"
#include "tests/mission/centre_line_map.hpp"
#include "tests/mission/laps.hpp"
#include "tests/mission/trips.hpp"

namespace fsae::mission {
namespace {

using namespace std::chrono_literals;

std::string first_line(const std::string& s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

// The first word of fsae-control's save-recording reply that names an existing file.
std::string existing_path_in(const std::string& text) {
  std::string word;
  std::istringstream in(text);
  while (in >> word) {
    while (!word.empty() && (word.back() == '\'' || word.back() == '"' || word.back() == ',' ||
                             word.back() == ')' || word.back() == '.')) {
      word.pop_back();
    }
    while (!word.empty() && (word.front() == '\'' || word.front() == '"' || word.front() == '(')) {
      word.erase(0, 1);
    }
    if (!word.empty() && std::filesystem::is_regular_file(word)) return word;
  }
  return {};
}

// The newest map file (.wyp, .geojson) under fsae-control's run directories: the reply to
// save-recording does not name it, and the save happens after the reply, off the loop.
std::string newest_map_under(const std::filesystem::path& root) {
  std::error_code ec;
  std::filesystem::path best;
  std::filesystem::file_time_type best_time{};
  for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    const auto& p = it->path();
    const std::string ext = p.extension().string();
    if (!it->is_regular_file() || (ext != ".wyp" && ext != ".geojson")) continue;
    const auto t = it->last_write_time();
    if (best.empty() || t > best_time) best = p, best_time = t;
  }
  return best.string();
}

struct ControlStatus {
  bool ok = false;
  unsigned laps = 0;
  bool autonomous = false;
  bool estimate_stale = true;
  std::string summary;  // for the reasons printed
};

ControlStatus parse_status(const CtlResult& r) {
  ControlStatus s;
  s.summary = first_line(r.output);
  if (r.exit_code != 0) return s;
  try {
    const nlohmann::json j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
    s.laps = j.at("laps").get<unsigned>();
    const std::string mode = j.at("car_mode").get<std::string>();
    s.autonomous = mode == "autonomous";
    s.estimate_stale = j.at("estimate_stale").get<bool>();
    s.summary = "car_mode " + mode + ", laps " + std::to_string(s.laps) + ", estimate " +
                (s.estimate_stale ? "stale" : "fresh") + ", emergency_reasons " +
                std::to_string(j.at("emergency_reasons").get<unsigned>()) + ", devices " +
                j.at("device_health").dump();
    s.ok = true;
  } catch (const std::exception& e) {
    s.summary = std::string("unreadable ctl status (") + e.what() + "): " + s.summary;
  }
  return s;
}

}  // namespace

Mission::Mission(CarRig& rig, Report& report, const MissionOptions& options,
                 const sim::Scenario& scenario)
    : rig_(rig), report_(report), options_(options), scenario_(scenario) {
  if (!rig_.control_is_whole_job()) {
    why_no_map_ = "fsae-control refused the whole job (" + first_line(rig_.control_refusal()) + ")";
  }
}

void Mission::missing(const std::string& step, const std::string& why) {
  progress("NOT RUN " + step + ": " + why);
  report_.not_run.push_back(step + ": " + why);
}

double Mission::lap_limit_s() const {
  return 20.0 + scenario_.track.length_m() / 2.0;  // the bench's limit: 2 m/s on average
}

bool Mission::control_ok(const std::vector<std::string>& words, const std::string& step) {
  const CtlResult r = rig_.control_ctl(words);
  if (r.exit_code == 0) return true;
  missing(step, "`fsae-control ctl " + words.front() + "` exit " + std::to_string(r.exit_code) +
                    ": " + first_line(r.output));
  return false;
}

Stopping Mission::wait_standstill(double event_time_s, double limit_s) {
  const std::int64_t end = rt::monotonic_now_ns() + static_cast<std::int64_t>(limit_s * 1e9);
  CarRig::SimStatus st = rig_.sim_status();
  while (std::fabs(st.speed_mps) >= kStandstillMps && rt::monotonic_now_ns() < end) {
    std::this_thread::sleep_for(10ms);
    st = rig_.sim_status();
  }
  // truth.csv is buffered by fsae-sim: wait for the rows up to the standstill seen.
  for (int i = 0; i < 300; ++i) {
    rig_.poll_truth();
    const auto& rows = rig_.all_truth();
    if (!rows.empty() && rows.back().time_s >= st.time_s) break;
    std::this_thread::sleep_for(10ms);
  }
  return stopping(rig_.all_truth(), event_time_s);
}

bool Mission::estimate_ready(std::string& why) {
  if (!rig_.control_is_whole_job()) return true;
  // A fresh fsae-control needs fixes before its estimate is usable; arming before that only
  // trips on its stale-estimate emergency.
  ControlStatus cs;
  for (int i = 0; i < 60; ++i) {
    cs = parse_status(rig_.control_ctl({"status"}));
    if (cs.ok && !cs.estimate_stale) return true;
    std::this_thread::sleep_for(300ms);
  }
  why = "fsae-control's estimate stayed stale for 18 s (" + cs.summary + ")";
  return false;
}

bool Mission::arm_to_driving(std::string& why) {
  if (!estimate_ready(why)) return false;
  // A trip while arming (the supervisor's read-back or timeouts, when a loaded shared machine
  // stalls a process past them) is the safety chain doing its job; the mission notes it and
  // arms again, twice at most, as an operator would.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (rig_.to_driving()) return true;
    const auto trip = static_cast<safety::TripReason>(rig_.status().trip_reason);
    if (rig_.state() != safety::State::emergency || trip == safety::TripReason::control_emergency) {
      break;
    }
    report_.progress_notes.push_back("arming tripped (" + std::string(safety::to_string(trip)) +
                                     "); armed again");
    progress(report_.progress_notes.back());
  }
  if (rig_.to_driving()) return true;
  why = "arming: " + rig_.why();
  const auto latched = safety::cause_bit(safety::TripReason::control_emergency);
  if (!rig_.control_is_whole_job() || (rig_.status().causes & latched) == 0) return false;
  // fsae-control's emergency outlived the operator's `ctl mode idle`: say so, then restart it
  // (as a mechanic would) so the steps after this one still run.
  missing("fsae-control's emergency cleared by `ctl mode idle`",
          "emergency code " + std::to_string(rig_.status().control_emergency_code) +
              " stayed latched; fsae-control restarted");
  rig_.restart(Proc::control);
  if (!estimate_ready(why)) return false;
  if (map_loaded_) map_loaded_ = control_ok({"load-map", map_file_}, "reload the map");
  if (rig_.to_driving()) return true;
  why = "arming after restarting fsae-control: " + rig_.why();
  return false;
}

void Mission::record() {
  record_lap();
  if (!map_loaded_ && rig_.control_is_whole_job() && rig_.state() == safety::State::emergency) {
    // Cut short by a trip (noted with its reason): one more try before the stand-in map.
    report_.progress_notes.push_back("recording cut short: " + why_no_map_ + "; recorded again");
    progress(report_.progress_notes.back());
    const std::string step = "record a lap with the simulated driver";
    std::erase_if(report_.not_run, [&](const std::string& n) { return n.rfind(step, 0) == 0; });
    record_lap();
  }
  if (!map_loaded_ && rig_.control_is_whole_job()) load_centre_line_map();
}

void Mission::record_lap() {
  const std::string step = "record a lap with the simulated driver";
  if (!rig_.control_is_whole_job()) return missing(step, why_no_map_);
  progress("arming to record a lap");
  std::string why;
  if (!arm_to_driving(why)) return missing(step, why);
  char speed[32];
  std::snprintf(speed, sizeof speed, "%.1f", options_.record_speed_mps);
  const std::string reply = rig_.sim_ctl({"driver", "on", speed});
  if (reply.rfind("error", 0) == 0) {
    why_no_map_ =
        "fsae-sim has no simulated driver (`ctl driver on`: " + reply.substr(0, reply.find(';')) +
        ")";
    return missing(step, why_no_map_);
  }
  if (!control_ok({"mode", "record"}, step)) {
    (void)rig_.sim_ctl({"driver", "off"});
    why_no_map_ = "record mode refused";
    return;
  }
  rig_.poll_truth();
  const std::size_t first = rig_.all_truth().size();
  progress("recording: the simulated driver drives a lap at " + std::string(speed) + " m/s");
  const double lap_m = scenario_.track.length_m();
  const std::int64_t end = rt::monotonic_now_ns() + static_cast<std::int64_t>(lap_limit_s() * 1e9);
  double driven = 0;
  std::size_t at = first;
  while (driven < lap_m && rt::monotonic_now_ns() < end &&
         rig_.state() != safety::State::emergency) {
    std::this_thread::sleep_for(50ms);
    rig_.poll_truth();
    const auto& rows = rig_.all_truth();
    for (; at + 1 < rows.size(); ++at) {
      driven += std::hypot(rows[at + 1].east_m - rows[at].east_m,
                           rows[at + 1].north_m - rows[at].north_m);
    }
  }
  const std::vector<TruthSample> lap(rig_.all_truth().begin() + static_cast<long>(first),
                                     rig_.all_truth().end());
  true_path_ = thin_path(lap, 0.2);
  const std::string state_at_end = rig_.describe();
  const CtlResult saved = rig_.control_ctl({"save-recording"});
  (void)rig_.sim_ctl({"driver", "off"});
  (void)wait_standstill(rig_.sim_status().time_s, 20);
  if (driven < lap_m) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "the simulated driver covered %.1f m of the %.1f m lap (",
                  driven, lap_m);
    why_no_map_ = buf + state_at_end + ")";
    return missing(step, why_no_map_);
  }
  if (saved.exit_code != 0) {
    why_no_map_ = "save-recording refused: " + first_line(saved.output);
    return missing(step, why_no_map_);
  }
  map_file_ = existing_path_in(saved.output);
  for (int i = 0; i < 50 && map_file_.empty(); ++i) {  // up to 5 s for the non-RT save
    map_file_ = newest_map_under(control_run_root(rig_.settings()));
    if (map_file_.empty()) std::this_thread::sleep_for(100ms);
  }
  if (map_file_.empty()) {
    why_no_map_ = "save-recording named no map file: " + first_line(saved.output);
    return missing(step, why_no_map_);
  }
  if (!control_ok({"load-map", map_file_}, "load the recorded map")) {
    why_no_map_ = "load-map refused";
    return;
  }
  map_loaded_ = true;
  progress("recorded " + std::to_string(true_path_.size()) + " path points; map " + map_file_);
}

void Mission::load_centre_line_map() {
  try {
    const CentreLine c =
        write_centre_line_map(scenario_, rig_.settings().run_dir / "centre-line.wyp");
    if (!control_ok({"load-map", c.map_file.string()}, "load the centre-line map")) return;
    true_path_ = c.path;
    map_file_ = c.map_file.string();
    map_loaded_ = true;
    centre_line_ = true;
    progress("driving a map of the scenario's centre line instead (" + map_file_ +
             "): its laps are measured against the centre line, not comparable with the "
             "in-process benchmark");
  } catch (const std::exception& e) {
    missing("centre-line map", e.what());
  }
}

void Mission::autonomous() {
  const std::string step = "autonomous laps";
  if (!map_loaded_) return missing(step, why_no_map_);
  progress("arming for " + std::to_string(options_.laps) + " autonomous laps");
  std::string why;
  if (!arm_to_driving(why)) return missing(step, why);
  rig_.poll_truth();
  const std::size_t first = rig_.all_truth().size();
  if (!control_ok({"mode", "autonomous", "--laps", std::to_string(options_.laps)}, step)) return;
  const std::int64_t end =
      rt::monotonic_now_ns() + static_cast<std::int64_t>(options_.laps * lap_limit_s() * 1e9);
  ControlStatus cs;
  while (rt::monotonic_now_ns() < end) {
    std::this_thread::sleep_for(500ms);
    cs = parse_status(rig_.control_ctl({"status"}));
    if (cs.ok && (!cs.autonomous || cs.laps >= static_cast<unsigned>(options_.laps))) break;
    if (rig_.state() == safety::State::emergency) break;  // tripped: said below
  }
  (void)wait_standstill(rig_.sim_status().time_s, 20);
  const std::vector<TruthSample> rows(rig_.all_truth().begin() + static_cast<long>(first),
                                      rig_.all_truth().end());
  const std::vector<Lap> laps = split_laps(rows, true_path_.front(), 4.0, 15.0);
  for (std::size_t i = 0; i < laps.size() && i < static_cast<std::size_t>(options_.laps); ++i) {
    const CrossTrack x = cross_track(rows, laps[i], true_path_, scenario_.track.closed());
    LapFigures f;
    f.xtrack_rms_m = x.rms_m;
    f.xtrack_max_m = x.max_m;
    f.lap_s = laps[i].lap_s;
    if (centre_line_) f.against = "centre line";
    report_.laps.push_back(f);
    char buf[120];
    std::snprintf(buf, sizeof buf, "lap %zu: %.1f s, cross-track RMS %.3f m, max %.2f m", i + 1,
                  f.lap_s, f.xtrack_rms_m, f.xtrack_max_m);
    progress(buf);
  }
  if (laps.size() < static_cast<std::size_t>(options_.laps)) {
    missing(step, std::to_string(laps.size()) + " of " + std::to_string(options_.laps) +
                      " laps completed (fsae-control reported " + std::to_string(cs.laps) + "; " +
                      rig_.describe() + ")");
  }
}

double Mission::start_lap(std::string& why_at_rest) {
  if (!arm_to_driving(why_at_rest)) return -1;
  if (!map_loaded_) {
    why_at_rest = why_no_map_;
    return 0;
  }
  (void)rig_.control_ctl({"mode", "idle"});  // from stopped (a finished run), as an operator would
  const CtlResult r = rig_.control_ctl({"mode", "autonomous", "--laps", "1"});
  if (r.exit_code != 0) {
    why_at_rest = "autonomous refused: " + first_line(r.output);
    return 0;
  }
  // At speed: 80 % of the autonomous laps' fastest, or 4 m/s, within 12 s.
  double target = 4.0;
  for (const TruthSample& t : rig_.all_truth()) target = std::max(target, 0.8 * t.speed_mps);
  target = std::min(target, 0.8 * scenario_.vehicle.top_speed_mps);
  const std::int64_t end = rt::monotonic_now_ns() + 12'000'000'000;
  CarRig::SimStatus st = rig_.sim_status();
  while (st.speed_mps < target && rt::monotonic_now_ns() < end) {
    std::this_thread::sleep_for(20ms);
    st = rig_.sim_status();
  }
  if (st.speed_mps < 1.0) {
    why_at_rest = "the car did not move within 12 s of `mode autonomous --laps 1` (" +
                  parse_status(rig_.control_ctl({"status"})).summary + "; " + rig_.describe() +
                  (st.ebrake_latched ? "; the Arduino's e-brake is latched" : "") + ")";
    return 0;
  }
  return st.speed_mps;
}

void Mission::stop_during_lap() {
  const std::string step = "STOP at the base station during a lap";
  progress("STOP during a lap");
  std::string why;
  const double v = start_lap(why);
  if (v < 0) return missing(step, why);
  if (rig_.brake().applied())
    return missing(step, "the brake was applied before the press (" + rig_.describe() + ")");
  const CarRig::SimStatus st = rig_.sim_status();
  const std::int64_t t0 = rig_.press_stop();
  const bool braked = safety::test::wait_until([&] { return rig_.brake().applied(); }, 2000ms);
  if (braked)
    report_.stop.to_brake_ms.push_back(static_cast<double>(*rig_.brake().applied_since_ns() - t0) /
                                       1e6);
  const Stopping s = wait_standstill(st.time_s, 20);
  report_.stop.speed_mps = st.speed_mps;
  report_.stop.limit_m = braking_distance_m(scenario_.vehicle, st.speed_mps) + kKillMarginM;
  if (v >= 1.0) {  // at rest the check is not run (listed below)
    report_.stop.expected_trip = expected_trip("STOP").reason;
    report_.stop.trip = observed_trip(rig_, "STOP");
  }
  if (s.reached) {
    report_.stop.to_standstill_s = s.to_standstill_s;
    report_.stop.distance_m = s.distance_m;
  }
  if (!braked)
    missing(step, "the brake line stayed released 2 s after STOP (" + rig_.describe() + ")");
  if (v < 1.0) missing(step + " (pressed at rest)", why);
}

void Mission::stops_at_rest(int presses) {
  for (int i = 0; i < presses; ++i) {
    progress("STOP press " + std::to_string(i + 2) + " (in Driving, at rest)");
    std::string why;
    if (!arm_to_driving(why)) {
      missing("STOP press at rest", why);
      continue;
    }
    const std::int64_t t0 = rig_.press_stop();
    if (safety::test::wait_until([&] { return rig_.brake().applied(); }, 2000ms)) {
      report_.stop.to_brake_ms.push_back(
          static_cast<double>(*rig_.brake().applied_since_ns() - t0) / 1e6);
    } else {
      missing("STOP press at rest", "no brake within 2 s (" + rig_.describe() + ")");
    }
  }
}

}  // namespace fsae::mission
