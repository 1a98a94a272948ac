#include "car/replay/replay.hpp"

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "car/app/control_job.hpp"
#include "car/cycle/control_cycle.hpp"
#include "car/replay/replay_streams.hpp"
#include "car/run/run_files.hpp"

namespace fsae::car {
namespace {

namespace fs = std::filesystem;

template <class T>
std::string text(const T& v) {
  std::ostringstream o;
  o.precision(17);
  if constexpr (sizeof(T) == 1) {
    o << static_cast<int>(v);
  } else {
    o << v;
  }
  return o.str();
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Takes exactly n messages of one ring, pumping its source as needed; false when the capture
// ends first.
template <class Queue, class Source>
bool take(Queue& q, Source& source, std::size_t n, std::vector<typename Queue::value_type>& out) {
  while (q.items.size() < n) {
    if (!source.pump()) return false;
  }
  out.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out[k] = q.items.front();
    q.items.pop_front();
  }
  return true;
}

struct Inputs {
  std::vector<drivers::nmea::GpsEpoch> gps;
  std::vector<drivers::xsens::XsensData> imu;
  std::vector<drivers::ibeo::IbeoScan> scans;
  std::vector<drivers::ibeo::IbeoObjectList> objects;
  std::vector<drivers::lowlevel::Status> lowlevel_status;
  std::vector<drivers::lowlevel::ErrorReport> lowlevel_errors;
  std::vector<msg::OperatorCommand> commands;
};

// The first output that differs, as (field, recorded, replayed); empty field when none.
void compare(const msg::CycleRecord& want, const CycleOutputs& got, ReplayResult& r) {
  const auto differ = [&](const char* field, const std::string& a, const std::string& b) {
    r.field = field;
    r.recorded = a;
    r.replayed = b;
  };
  msg::ActuatorCommand a = want.command, b = got.command;
  a.issued_ns = 0;  // stamped after the step
  b.issued_ns = 0;
  if (!same_bits(a, b)) {
    if (a.steer_cmd != b.steer_cmd)
      return differ("command.steer_cmd", text(a.steer_cmd), text(b.steer_cmd));
    if (a.throttle_cmd != b.throttle_cmd) {
      return differ("command.throttle_cmd", text(a.throttle_cmd), text(b.throttle_cmd));
    }
    if (a.brake_cmd != b.brake_cmd)
      return differ("command.brake_cmd", text(a.brake_cmd), text(b.brake_cmd));
    if (a.cycle != b.cycle) return differ("command.cycle", text(a.cycle), text(b.cycle));
    if (a.imu_read_ns != b.imu_read_ns) {
      return differ("command.imu_read_ns", text(a.imu_read_ns), text(b.imu_read_ns));
    }
    if (a.gps_read_ns != b.gps_read_ns) {
      return differ("command.gps_read_ns", text(a.gps_read_ns), text(b.gps_read_ns));
    }
    if (a.release_ns != b.release_ns)
      return differ("command.release_ns", text(a.release_ns), text(b.release_ns));
    return differ("command (version or reserved bytes)", text(a.version), text(b.version));
  }
  if (want.car_mode != got.state.car_mode) {
    return differ("car_mode", text(want.car_mode), text(got.state.car_mode));
  }
  if (want.control_mode != got.state.control_mode) {
    return differ("control_mode", text(want.control_mode), text(got.state.control_mode));
  }
  if (want.emergency_code != got.emergency_code) {
    return differ("emergency_code", text(want.emergency_code), text(got.emergency_code));
  }
  const double* w[] = {&want.east_m,    &want.north_m,       &want.heading_rad,
                       &want.speed_mps, &want.cross_track_m, &want.heading_error_rad};
  const double* g[] = {&got.state.east_m,    &got.state.north_m, &got.state.heading_rad,
                       &got.state.speed_mps, &got.cross_track_m, &got.heading_error_rad};
  const char* names[] = {"east_m",    "north_m",       "heading_rad",
                         "speed_mps", "cross_track_m", "heading_error_rad"};
  for (int k = 0; k < 6; ++k) {
    if (!same_bits(*w[k], *g[k])) return differ(names[k], text(*w[k]), text(*g[k]));
  }
  if (want.offer_seen != static_cast<std::uint8_t>(got.offer_seen)) {
    return differ("offer_seen", text(want.offer_seen),
                  text(static_cast<std::uint8_t>(got.offer_seen)));
  }
}

void fill_drops(const EventLog& log, ReplayStreams& s) {
  for (const msg::RunEvent& e : log.events) {
    if (e.kind != static_cast<std::uint32_t>(msg::RunEventKind::ring_drop)) continue;
    switch (static_cast<msg::RunStream>(e.stream)) {
      case msg::RunStream::gps:
        s.to.gps.dropped.push_back(e.index);
        break;
      case msg::RunStream::imu:
        s.to.imu.dropped.push_back(e.index);
        break;
      case msg::RunStream::scans:
        s.to.scans.dropped.push_back(e.index);
        break;
      case msg::RunStream::objects:
        s.to.objects.dropped.push_back(e.index);
        break;
      case msg::RunStream::lowlevel_status:
        s.to.lowlevel_status.dropped.push_back(e.index);
        break;
      case msg::RunStream::lowlevel_errors:
        s.to.lowlevel_errors.dropped.push_back(e.index);
        break;
      case msg::RunStream::commands:
        break;
    }
  }
}

std::uint64_t summary_capture_drops(const fs::path& dir, bool& present) {
  std::ifstream in(dir / "summary.json");
  present = static_cast<bool>(in);
  if (!present) return 0;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  std::uint64_t n = 0;
  if (j.is_object() && j.contains("run") && j["run"].contains("records_dropped")) {
    for (const char* k : {"gps_capture", "imu_capture", "lidar_capture", "lowlevel_capture"}) {
      n += j["run"]["records_dropped"].value(k, std::uint64_t{0});
    }
  }
  return n;
}

}  // namespace

JobSettings load_run_settings(const fs::path& dir) {
  const fs::path file = dir / "config.toml";
  if (!fs::exists(file)) {
    throw std::runtime_error(dir.string() + ": no config.toml (not an fsae-control run directory)");
  }
  config::Loader loader;
  rt::LoopParams loop{};
  LoopOnlyParams loop_only{};
  JobSettings job{};
  bind_control_sections(loader, loop, loop_only, job, true);
  loader.load_file(file);
  job.loop = loop;
  return job;
}

ReplayResult replay_run(const fs::path& dir) {
  ReplayResult r;
  const JobSettings job = load_run_settings(dir);
  const CycleLog cycles = read_cycle_log(dir / "cycles.bin");
  const EventLog events = read_event_log(dir / "events.bin");
  r.partial_bytes = cycles.partial_bytes + events.partial_bytes;
  r.capture_dropped = summary_capture_drops(dir, r.summary_present);
  std::unique_ptr<ReplayStreams> s = open_replay_streams(dir);
  fill_drops(events, *s);
  ControlCycle cycle(job_cycle_config(job));
  auto out = std::make_unique<CycleOutputs>();
  auto map = std::make_unique<msg::Map>();
  Inputs in;
  std::size_t next_event = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const msg::CycleRecord& c : cycles.cycles) {
    const auto fail = [&](const std::string& field, const std::string& want,
                          const std::string& got) {
      r.first_cycle = c.cycle;
      r.field = field;
      r.recorded = want;
      r.replayed = got;
    };
    const auto& n = c.consumed;
    using S = msg::RunStream;
    const auto count = [&](S k) {
      return static_cast<std::size_t>(n[static_cast<std::size_t>(k)]);
    };
    const bool fed =
        take(s->to.gps, *s->gps, count(S::gps), in.gps) &&
        take(s->to.imu, *s->imu, count(S::imu), in.imu) &&
        take(s->to.scans, *s->lidar, count(S::scans), in.scans) &&
        take(s->to.objects, *s->lidar, count(S::objects), in.objects) &&
        take(s->to.lowlevel_status, *s->lowlevel, count(S::lowlevel_status), in.lowlevel_status) &&
        take(s->to.lowlevel_errors, *s->lowlevel, count(S::lowlevel_errors), in.lowlevel_errors);
    if (!fed) {
      fail("inputs", "messages the loop drained", "a capture ended first (truncated run?)");
      break;
    }
    in.commands.clear();
    for (; next_event < events.events.size() && events.events[next_event].cycle <= c.cycle;
         ++next_event) {
      const msg::RunEvent& e = events.events[next_event];
      if (e.cycle == c.cycle && e.kind == static_cast<std::uint32_t>(msg::RunEventKind::command)) {
        in.commands.push_back(e.command);
      }
    }
    if (in.commands.size() != count(S::commands)) {
      fail("commands", text(count(S::commands)), text(in.commands.size()) + " in events.bin");
      break;
    }
    const auto seen = static_cast<OfferSeen>(c.offer_seen);
    if (seen == OfferSeen::ready || seen == OfferSeen::rejected) {
      read_offered_map(dir, c.offer_generation, *map);
      (void)cycle.offer_map_blocking(*map, c.offer_generation);  // refusal reproduced by step
    }
    if (c.recording_held_seen == 0) cycle.release_recording();
    CycleInputs ci;
    ci.gps = in.gps;
    ci.imu = in.imu;
    ci.scans = in.scans;
    ci.objects = in.objects;
    ci.lowlevel_status = in.lowlevel_status;
    ci.lowlevel_errors = in.lowlevel_errors;
    ci.commands = in.commands;
    ci.safety.have = c.safety_have != 0;
    ci.safety.status = c.safety_status;
    for (std::size_t i = 0; i < msg::kDeviceCount; ++i) {
      ci.links[i] = static_cast<msg::DeviceHealth>(c.links[i]);
    }
    cycle.step(c.release_ns, ci, *out);
    ++r.cycles;
    compare(c, *out, r);
    if (!r.field.empty()) {
      r.first_cycle = c.cycle;
      break;
    }
    ++r.matched;
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!cycles.cycles.empty()) {
    r.run_s =
        static_cast<double>(cycles.cycles.back().release_ns - cycles.cycles.front().release_ns) *
        1e-9;
  }
  r.speedup = r.wall_s > 0 ? r.run_s / r.wall_s : 0;
  r.identical = r.field.empty() && r.matched == cycles.cycles.size() && !cycles.cycles.empty();
  if (cycles.cycles.empty() && r.field.empty()) {
    r.field = "cycles";
    r.recorded = "at least one cycle record";
    r.replayed = "cycles.bin has none";
  }
  return r;
}

nlohmann::ordered_json to_json(const ReplayResult& r) {
  nlohmann::ordered_json j = {{"identical", r.identical},
                              {"cycles", r.cycles},
                              {"matched", r.matched},
                              {"wall_s", r.wall_s},
                              {"run_s", r.run_s},
                              {"speedup", r.speedup},
                              {"partial_bytes", r.partial_bytes},
                              {"capture_dropped", r.capture_dropped},
                              {"summary_present", r.summary_present}};
  if (!r.identical) {
    j["first_difference"] = {{"cycle", r.first_cycle},
                             {"field", r.field},
                             {"recorded", r.recorded},
                             {"replayed", r.replayed}};
  }
  return j;
}

std::string describe(const ReplayResult& r) {
  std::ostringstream o;
  o.precision(3);
  if (r.identical) {
    o << "replay: " << r.matched << "/" << r.cycles << " cycles identical in " << r.wall_s
      << " s for " << r.run_s << " s of run (" << r.speedup << "x real time)";
  } else {
    o << "replay: cycle " << r.first_cycle << " differs in " << r.field << ": recorded "
      << r.recorded << ", replayed " << r.replayed << " (" << r.matched
      << " cycles matched before it)";
  }
  if (r.capture_dropped > 0) o << "; the run dropped " << r.capture_dropped << " capture records";
  if (!r.summary_present) o << "; no summary.json (the run did not end cleanly)";
  return o.str();
}

}  // namespace fsae::car
