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
#include "car/cycle/control_cycle.hpp"
#include "control/map/map_file.hpp"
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
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::localtime_r(&t, &tm);
  char name[64];
  std::strftime(name, sizeof name, "recorded-%Y%m%d-%H%M%S.wyp", &tm);
  return name;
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
  DeviceThreads devices;
  std::unique_ptr<SafetyWatch> watch;
  std::optional<ipc::ShmObject<msg::ControlShm>> control;
  rt::LoopAccounting accounting;
  std::unique_ptr<Drained> drained = std::make_unique<Drained>();
  CycleOutputs out{};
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
        devices(s.devices),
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
      const std::string error = cycle.offer_map_blocking(*map_copy, r.generation);
      maps_offered.fetch_add(1);
      if (!error.empty()) warn("map generation " + std::to_string(r.generation) + ": " + error);
    }
  }

  void save_recording() {
    if (!save_pending.load()) return;
    const std::filesystem::path dir = std::filesystem::path(settings.app.run_dir_root) / "maps";
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::filesystem::path path = dir / map_file_name();
    const control::map::Status st = control::map::save_map_file_blocking(path, cycle.recorded_map());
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
    for (std::size_t k = 0; k < out.reply_count; ++k) {
      if (!shm.replies.try_push(out.replies[k])) ++replies_dropped;
    }
    if (out.map_request_slot >= 0 &&
        map_requests.try_push({static_cast<std::uint32_t>(out.map_request_slot),
                               out.map_request_generation})) {
      map_wake.notify_rt();
    }
    if (out.recording_ready && !save_pending.load(std::memory_order_relaxed)) {
      save_pending.store(true);
      saver_wake.notify_rt();
    }
  }
};

ControlJob::ControlJob(const JobSettings& settings, Log info, Log warn) {
  check_loop_stack(settings.loop);
  drivers::check_below_loop(settings.devices.readers, settings.loop);
  JobSettings s = settings;
  s.cycle.period_ns = rt::period_ns(s.loop);
  s.cycle.lidar_layers = drivers::ibeo::make_layer_table(s.devices.ibeo);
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
    m.control.emplace(ipc::ShmObject<msg::ControlShm>::create(s.app.control_shm_name,
                                                               ipc::IfExists::kReplace));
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
  if (std::string e = m.devices.start_blocking(); !e.empty()) return e;
  if (!m.watch) m.warn("no watchdog segment (safety_link.shm_name is empty): the car stays braked");
  m.map_thread = std::thread([&m] { m.helper_loop(m.map_wake, [&m] { m.serve_maps(); }); });
  m.saver_thread =
      std::thread([&m] { m.helper_loop(m.saver_wake, [&m] { m.save_recording(); }); });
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
  r.devices = m.devices.reports();
  const DeviceRings& rings = m.devices.rings();
  r.ring_drops = {rings.gps.drops(),     rings.imu.drops(),        rings.scans.drops(),
                  rings.lowlevel_status.drops(), rings.objects.drops(),
                  rings.lowlevel_errors.drops()};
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

}  // namespace fsae::car
