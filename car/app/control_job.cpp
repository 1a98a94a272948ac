#include "car/app/control_job.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "car/app/heartbeat_writer.hpp"
#include "car/app/safety_watch.hpp"
#include "car/app/scan_publish.hpp"
#include "car/cycle/control_cycle.hpp"
#include "car/run/run_files.hpp"
#include "config/to_toml.hpp"
#include "control/map/map_file.hpp"
#include "drivers/reader/link_params.hpp"
#include "drivers/reader/reader_params.hpp"
#include "ipc/shm_segment.hpp"
#include "msg/control_segment.hpp"

namespace fsae::car {
namespace {

struct MapRequest {
  std::uint32_t slot = 0;
  std::uint32_t generation = 0;
};

// What one cycle drained, in fixed arrays as large as the rings (filled on the loop, by copy).
struct Drained {
  std::array<drivers::nmea::GpsEpoch, decltype(DeviceRings::gps)::capacity()> gps;
  std::array<drivers::xsens::XsensData, decltype(DeviceRings::imu)::capacity()> imu;
  std::array<drivers::ibeo::IbeoScan, decltype(DeviceRings::scans)::capacity()> scans;
  std::array<drivers::ibeo::IbeoObjectList, decltype(DeviceRings::objects)::capacity()> objects;
  std::array<drivers::lowlevel::Status, decltype(DeviceRings::lowlevel_status)::capacity()>
      lowlevel_status;
  std::array<drivers::lowlevel::ErrorReport, decltype(DeviceRings::lowlevel_errors)::capacity()>
      lowlevel_errors;
  std::array<msg::OperatorCommand, msg::kOperatorRingSlots> commands;
};

template <class Ring, class Array>
std::size_t drain(Ring& ring, Array& out) noexcept {
  std::size_t n = 0;
  while (n < out.size() && ring.try_pop(out[n])) ++n;
  return n;
}

std::string map_file_name() {
  return local_time_text("recorded-%Y%m%d-%H%M%S.wyp");
}

// A crashed run's pid may since belong to another program: only a live fsae-control counts.
bool is_fsae_control(pid_t pid) {
  std::ifstream comm("/proc/" + std::to_string(pid) + "/comm");
  std::string name;
  std::getline(comm, name);
  return name == "fsae-control";
}

}  // namespace

struct ControlJob::Impl {
  JobSettings settings;
  Log info, warn;
  ControlCycle cycle;
  std::unique_ptr<RunRings> run_rings = std::make_unique<RunRings>();  // before devices
  std::unique_ptr<RunWriter> run;
  msg::CycleRecord record{};
  DeviceThreads devices;
  std::unique_ptr<SafetyWatch> watch;
  std::optional<ipc::ShmObject<msg::ControlShm>> control;
  rt::LoopAccounting accounting;
  std::unique_ptr<Drained> drained = std::make_unique<Drained>();
  CycleOutputs out{};
  // The live view's scan, built on the loop when the cycle processed a new one (issue 14).
  std::unique_ptr<msg::ScanSnapshot> scan_snapshot = std::make_unique<msg::ScanSnapshot>();
  std::uint64_t scans_published = 0;
  LidarOffset lidar_offset{settings.cycle.vehicle.lidar_from_antenna_x_m(),
                           settings.cycle.vehicle.lidar_from_antenna_y_m()};
  HeartbeatBeat beat;
  std::uint64_t operator_commands = 0, replies_dropped = 0;

  // Map thread: a load_map's slot copied out of the segment and offered to the cycle.
  ipc::SpscRing<MapRequest, 8> map_requests;
  drivers::WakeSignal map_wake;
  std::unique_ptr<msg::Map> map_copy = std::make_unique<msg::Map>();
  std::atomic<std::uint64_t> maps_offered{0};
  // Saver thread: a finished recording written atomically, then released.
  std::atomic<bool> save_pending{false};
  drivers::WakeSignal saver_wake;
  std::atomic<std::uint64_t> maps_saved{0};
  std::atomic<bool> helpers_stop{false};
  std::thread map_thread, saver_thread;

  Impl(const JobSettings& s, Log i, Log w)
      : settings(s),
        info(std::move(i)),
        warn(std::move(w)),
        cycle(s.cycle),
        devices(s.devices, run_rings.get()),
        accounting(rt::period_ns(s.loop), static_cast<std::uint32_t>(s.loop.histogram_bound_us)) {}

  // Non-RT: sleeps on its wake signal, with a bound so a stop is seen.
  void helper_loop(drivers::WakeSignal& wake, const std::function<void()>& body) {
    while (!helpers_stop.load()) {
      const std::uint32_t seen = wake.sequence();
      body();
      (void)wake.wait_until_blocking(seen, rt::monotonic_now_ns() + 100'000'000);
    }
  }

  void serve_maps() {
    MapRequest r;
    while (map_requests.try_pop(r)) {
      *map_copy = control->get()->map_slots[r.slot];
      // Byte for byte, before it is offered, so a replay can offer the same map.
      try {
        if (run) write_offered_map(run->dir(), *map_copy, r.generation);
      } catch (const std::exception& e) {
        warn(e.what());
      }
      const std::string error = cycle.offer_map_blocking(*map_copy, r.generation);
      maps_offered.fetch_add(1);
      if (!error.empty()) warn("map generation " + std::to_string(r.generation) + ": " + error);
    }
  }

  void save_recording() {
    if (!save_pending.load()) return;
    const std::filesystem::path dir =
        run ? run->dir() / "maps" : std::filesystem::path(settings.app.run_dir_root) / "maps";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::filesystem::path path = dir / map_file_name();
    const control::map::Status st =
        control::map::save_map_file_blocking(path, cycle.recorded_map());
    if (st.ok()) {
      info("recorded map saved to " + path.string());
      maps_saved.fetch_add(1);
    } else {
      warn("recorded map not saved: " + st.error);
    }
    cycle.release_recording();
    save_pending.store(false);
  }

  // RT: one cycle. Drain, step, hand out.
  void work(const rt::CycleContext& cx) noexcept {
    Drained& b = *drained;
    DeviceRings& r = devices.rings();
    msg::ControlShm& shm = *control->get();
    CycleInputs in;
    in.gps = {b.gps.data(), drain(r.gps, b.gps)};
    in.imu = {b.imu.data(), drain(r.imu, b.imu)};
    in.scans = {b.scans.data(), drain(r.scans, b.scans)};
    in.objects = {b.objects.data(), drain(r.objects, b.objects)};
    in.lowlevel_status = {b.lowlevel_status.data(), drain(r.lowlevel_status, b.lowlevel_status)};
    in.lowlevel_errors = {b.lowlevel_errors.data(), drain(r.lowlevel_errors, b.lowlevel_errors)};
    in.commands = {b.commands.data(), drain(shm.commands, b.commands)};
    operator_commands += in.commands.size();
    msg::SafetyShm* safety = watch ? watch->current_rt() : nullptr;
    in.safety.have = safety != nullptr && safety->watchdog.try_load(in.safety.status);
    for (std::size_t i = 0; i < msg::kDeviceCount; ++i) {
      in.links[i] = devices.link_health_rt(static_cast<msg::Device>(i));
    }
    cycle.step(cx.release_ns, in, out);

    const std::int64_t now_ns = rt::monotonic_now_ns();
    out.command.issued_ns = now_ns;
    if (r.commands.try_push(out.command)) devices.writer_wake().notify_rt();
    if (safety != nullptr) beat.beat_rt(*safety, now_ns, now_ns - cx.wake_ns, out.emergency_code);
    out.state.compute_ns = now_ns - cx.wake_ns;
    out.state.deadline_misses = static_cast<std::uint64_t>(accounting.counters().deadline_misses);
    shm.state.store(out.state);
    if (cycle.scans_processed() != scans_published) {
      scans_published = cycle.scans_processed();
      fill_scan_snapshot(cycle.last_scan_points(), out.state, lidar_offset, scans_published,
                         *scan_snapshot);
      shm.scan.store(*scan_snapshot);
    }
    for (std::size_t k = 0; k < out.reply_count; ++k) {
      if (!shm.replies.try_push(out.replies[k])) ++replies_dropped;
    }
    if (out.map_request_slot >= 0 &&
        map_requests.try_push(
            {static_cast<std::uint32_t>(out.map_request_slot), out.map_request_generation})) {
      map_wake.notify_rt();
    }
    if (out.recording_ready && !save_pending.load(std::memory_order_relaxed)) {
      save_pending.store(true);
      saver_wake.notify_rt();
    }
    log_cycle(cx, in, now_ns - cx.wake_ns);
  }

  // RT: the cycle's record and events to the run writer's rings (full: dropped, counted).
  void log_cycle(const rt::CycleContext& cx, const CycleInputs& in,
                 std::int64_t compute_ns) noexcept {
    RunRings& rr = *run_rings;
    msg::CycleRecord& c = record;
    c.version = msg::CycleRecord::kVersion;
    c.cycle = out.command.cycle;
    c.release_ns = cx.release_ns;
    c.wake_ns = cx.wake_ns;
    c.compute_ns = compute_ns;
    const std::size_t counts[msg::kRunStreamCount] = {in.gps.size(),
                                                      in.imu.size(),
                                                      in.scans.size(),
                                                      in.objects.size(),
                                                      in.lowlevel_status.size(),
                                                      in.lowlevel_errors.size(),
                                                      in.commands.size()};
    for (std::size_t k = 0; k < msg::kRunStreamCount; ++k) {
      c.consumed[k] = static_cast<std::uint16_t>(counts[k]);
    }
    c.safety_have = in.safety.have ? 1 : 0;
    c.safety_status = in.safety.status;
    for (std::size_t i = 0; i < msg::kDeviceCount; ++i) {
      c.links[i] = static_cast<std::uint8_t>(in.links[i]);
    }
    c.offer_seen = static_cast<std::uint8_t>(out.offer_seen);
    c.offer_generation = out.offer_generation;
    c.recording_held_seen = out.recording_held_seen ? 1 : 0;
    c.car_mode = out.state.car_mode;
    c.control_mode = out.state.control_mode;
    c.emergency_code = out.emergency_code;
    c.command = out.command;
    c.east_m = out.state.east_m;
    c.north_m = out.state.north_m;
    c.heading_rad = out.state.heading_rad;
    c.speed_mps = out.state.speed_mps;
    c.cross_track_m = out.cross_track_m;
    c.heading_error_rad = out.heading_error_rad;
    (void)rr.cycles.try_push(c);
    msg::RunEvent e{};
    e.cycle = c.cycle;
    e.kind = static_cast<std::uint32_t>(msg::RunEventKind::command);
    for (const msg::OperatorCommand& command : in.commands) {
      e.command = command;
      (void)rr.loop_events.try_push(e);
    }
    if (out.offer_seen == OfferSeen::ready || out.offer_seen == OfferSeen::rejected) {
      e = {};
      e.cycle = c.cycle;
      e.kind = static_cast<std::uint32_t>(msg::RunEventKind::map_offer);
      e.generation = out.offer_generation;
      e.detail = c.offer_seen;
      (void)rr.loop_events.try_push(e);
    }
  }
};

void bind_control_sections(config::Loader& loader, rt::LoopParams& loop, LoopOnlyParams& loop_only,
                           JobSettings& job, bool whole_job) {
  loader.bind(rt::loop_section(), loop);
  loader.bind(loop_only_section(), loop_only);
  loader.bind(safety_link_section(), job.safety_link);
  if (!whole_job) return;
  // Every section the whole job uses, the cycle's included, so --print-config shows them.
  loader.bind(app_section(), job.app);
  loader.bind(rt::readiness_section(), job.rtcheck);
  loader.bind(drivers::reader_section(), job.devices.readers);
  loader.bind(drivers::link_section(), job.devices.links);
  loader.bind(drivers::nmea::nmea_section(), job.devices.nmea);
  loader.bind(drivers::xsens::xsens_params(), job.devices.xsens);
  loader.bind(drivers::ibeo::ibeo_section(), job.devices.ibeo);
  loader.bind(drivers::lowlevel::lowlevel_section(), job.devices.lowlevel);
  bind_cycle_config(loader, job.cycle);
}

rt::ReadinessInputs readiness_inputs(const JobSettings& settings) {
  rt::ReadinessInputs in;
  // A JobSettings built in code, not bound to the config, has no root: the machine's own.
  if (!settings.rtcheck.root.empty()) in.root = settings.rtcheck.root;
  in.loop_cpu = settings.loop.cpu;
  in.loop_priority = settings.loop.fifo_priority;
  in.lock_memory = settings.loop.lock_memory;
  const DeviceEndpoints& e = settings.devices.endpoints;
  for (const std::string* path : {&e.gps_path, &e.imu_path, &e.lowlevel_path}) {
    in.serial_ttys.push_back(rt::tty_name_of(*path));
  }
  return in;
}

CycleConfig job_cycle_config(const JobSettings& settings) {
  CycleConfig c = settings.cycle;
  c.period_ns = rt::period_ns(settings.loop);
  c.lidar_layers = drivers::ibeo::make_layer_table(settings.devices.ibeo);
  return c;
}

ControlJob::ControlJob(const JobSettings& settings, Log info, Log warn) {
  check_loop_stack(settings.loop);
  drivers::check_below_loop(settings.devices.readers, settings.loop);
  JobSettings s = settings;
  s.cycle = job_cycle_config(settings);
  s.devices.require_rt = s.loop.require_rt;
  s.devices.writer_stale_after_s = s.app.writer_stale_after_s;
  s.devices.startup_timeout_s = s.app.startup_timeout_s;
  s.devices.latency_from_cycle =
      static_cast<std::uint64_t>(std::llround(s.loop.warmup_s * s.loop.rate_hz));
  impl_ = std::make_unique<Impl>(s, std::move(info), std::move(warn));
}

ControlJob::~ControlJob() {
  Impl& m = *impl_;
  m.helpers_stop.store(true);
  m.map_wake.notify_rt();
  m.saver_wake.notify_rt();
  if (m.map_thread.joinable()) m.map_thread.join();
  if (m.saver_thread.joinable()) m.saver_thread.join();
  m.devices.stop();
  if (m.watch) m.watch->stop();
  if (m.control) ipc::ShmSegment::remove(m.settings.app.control_shm_name);
}

std::string ControlJob::start_blocking() {
  Impl& m = *impl_;
  const JobSettings& s = m.settings;
  // Checked before anything is created, so a refusal leaves nothing behind; otherwise logged
  // once the devices opened, after any error naming a missing device (the one to fix first).
  const rt::ReadinessReport readiness = rt::check_readiness(readiness_inputs(s));
  const std::string verdict = rt::verdict_line(readiness) + " (fsae-rtcheck for the fixes)";
  if (s.loop.require_rt && !readiness.ready()) {
    m.warn(verdict);
    std::string failed;
    for (const std::string& name : readiness.failed_names())
      failed += (failed.empty() ? "" : ", ") + name;
    return "loop.require_rt is set and this PC is not ready for real-time work: failed " + failed;
  }
  try {
    // A segment whose creator still runs is another car on this name: refuse, naming it.
    try {
      const auto other = ipc::ShmObject<msg::ControlShm>::attach(s.app.control_shm_name);
      const auto pid = static_cast<pid_t>(other.segment().header().creator_pid);
      if (pid > 0 && pid != ::getpid() && ::kill(pid, 0) == 0 && is_fsae_control(pid)) {
        return "car.app.control_shm_name " + s.app.control_shm_name +
               ": in use by a running fsae-control (pid " + std::to_string(pid) + ")";
      }
    } catch (const ipc::ShmError&) {
      // None, or not ours: replaced below.
    }
    // Replace: a segment left by a crashed run must not keep the operator talking to nobody.
    m.control.emplace(
        ipc::ShmObject<msg::ControlShm>::create(s.app.control_shm_name, ipc::IfExists::replace));
  } catch (const ipc::ShmError& e) {
    return std::string("car.app.control_shm_name: ") + e.what();
  }
  if (!s.safety_link.shm_name.empty()) {
    m.watch = std::make_unique<SafetyWatch>(
        s.safety_link.shm_name,
        std::chrono::milliseconds(std::llround(s.app.watchdog_poll_s * 1e3)), m.warn);
    const std::string error = m.watch->attach_first_blocking(
        std::chrono::milliseconds(std::llround(s.safety_link.attach_wait_s * 1e3)));
    if (!error.empty()) return error;
    m.watch->start();
  }
  if (std::string e = m.devices.open_or_refuse_blocking(); !e.empty()) return e;
  (readiness.ready() ? m.info : m.warn)(verdict);
  // After the devices opened (a refused start leaves no run behind), before their start-ups
  // (whose "stream starts here" markers wait in the rings for the writer).
  try {
    RunSettings rs;
    rs.root = s.app.run_dir_root;
    rs.max_mb = s.app.run_max_mb;
    rs.config_toml = s.config_toml;
    rs.setup_toml = {config::to_toml(drivers::nmea::nmea_section(), s.devices.nmea),
                     config::to_toml(drivers::xsens::xsens_params(), s.devices.xsens),
                     config::to_toml(drivers::ibeo::ibeo_section(), s.devices.ibeo),
                     config::to_toml(drivers::lowlevel::lowlevel_section(), s.devices.lowlevel)};
    m.run = std::make_unique<RunWriter>(rs, *m.run_rings, m.warn);
    m.run->start();
    m.info("run directory " + m.run->dir().string());
  } catch (const std::exception& e) {
    return std::string("car.app.run_dir_root: ") + e.what();
  }
  if (std::string e = m.devices.start_blocking(); !e.empty()) return e;
  if (!m.watch) m.warn("no watchdog segment (safety_link.shm_name is empty): the car stays braked");
  m.map_thread = std::thread([&m] { m.helper_loop(m.map_wake, [&m] { m.serve_maps(); }); });
  m.saver_thread = std::thread([&m] { m.helper_loop(m.saver_wake, [&m] { m.save_recording(); }); });
  return "";
}

JobResult ControlJob::run_blocking(rt::RtLog& log, const std::atomic<bool>& stop_requested,
                                   double duration_s) {
  Impl& m = *impl_;
  const std::int64_t max_cycles =
      duration_s > 0 ? std::llround(duration_s * m.settings.loop.rate_hz) : -1;
  JobResult r;
  r.loop = run_rt_loop_blocking(m.settings.loop, m.accounting, max_cycles, stop_requested, log,
                                [&m](const rt::CycleContext& cx) { m.work(cx); });
  m.devices.stop();
  if (m.run) {
    m.run->stop_blocking();
    r.run = m.run->totals();
    r.run_dir = m.run->dir().string();
  }
  r.devices = m.devices.reports();
  const DeviceRings& rings = m.devices.rings();
  r.ring_drops = {rings.gps.drops(),     rings.imu.drops(),
                  rings.scans.drops(),   rings.lowlevel_status.drops(),
                  rings.objects.drops(), rings.lowlevel_errors.drops()};
  r.writer = m.devices.writer_counters();
  r.release_to_write = m.devices.writer_latency().release_to_write.summary();
  r.imu_to_write = m.devices.writer_latency().imu_to_write.summary();
  r.gps_to_write = m.devices.writer_latency().gps_to_write.summary();
  r.operator_commands = m.operator_commands;
  r.replies_dropped = m.replies_dropped;
  r.maps_offered = m.maps_offered.load();
  r.maps_saved = m.maps_saved.load();
  r.watchdog_attachments = m.watch ? m.watch->attachments() : 0;
  return r;
}

const rt::LatencyHistogram& ControlJob::wake_latency() const noexcept {
  return impl_->accounting.wake_latency();
}

nlohmann::ordered_json to_run_json(const RunTotals& t, const std::string& dir) {
  const double mb = static_cast<double>(t.bytes_written) * 1e-6;
  nlohmann::ordered_json dropped = nlohmann::ordered_json::object();
  for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
    dropped[std::string(kDeviceFileNames[d]) + "_capture"] = t.capture_dropped[d];
  }
  dropped["cycles"] = t.cycles_dropped;
  dropped["events"] = t.events_dropped;
  dropped["after_cap"] = t.not_written_after_cap;
  return {{"dir", dir},
          {"bytes_written", t.bytes_written},
          {"seconds", t.seconds},
          {"mb_per_min", t.seconds > 0 ? mb / (t.seconds / 60.0) : 0.0},
          {"cycles_written", t.cycles_written},
          {"events_written", t.events_written},
          {"capture_records_written", t.capture_records_written},
          {"records_dropped", dropped},
          {"recording_stopped_at_cap", t.capped}};
}

}  // namespace fsae::car
