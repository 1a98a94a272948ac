#include "car/app/device_threads.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <type_traits>

#include "car/run/stream_routers.hpp"
#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/reader/ibeo_configure.hpp"
#include "drivers/reader/mtk_configure.hpp"
#include "drivers/reader/reader_thread.hpp"
#include "drivers/reader/xsens_configure.hpp"
#include "drivers/transport/serial_port.hpp"
#include "drivers/transport/tcp_client.hpp"
#include "drivers/xsens/xsens_configurator.hpp"
#include "drivers/xsens/xsens_parser.hpp"
#include "rt/clock.hpp"

namespace fsae::car {
namespace {

using namespace drivers;

int ms(double s) {
  return static_cast<int>(std::lround(s * 1e3));
}

// A refused push becomes a ring_drop event for the run directory (fsae-replay removes that
// message); without a run directory it is only counted.
struct DropToEvents {
  DeviceEventRing* events = nullptr;
  void operator()(msg::RunStream stream, std::uint64_t index) const noexcept {
    if (events == nullptr) return;
    msg::RunEvent e{};
    e.kind = static_cast<std::uint32_t>(msg::RunEventKind::ring_drop);
    e.stream = static_cast<std::uint32_t>(stream);
    e.index = index;
    (void)events->try_push(e);  // full: counted by the ring, reported in summary.json
  }
};
template <class Ring>
using Numbered = NumberedRing<Ring, DropToEvents>;

// Each device's rings, numbered (car/run/stream_routers.hpp routes into them).
struct GpsTargets {
  Numbered<decltype(DeviceRings::gps)> gps;
};
struct ImuTargets {
  Numbered<decltype(DeviceRings::imu)> imu;
};
struct LidarTargets {
  Numbered<decltype(DeviceRings::scans)> scans;
  Numbered<decltype(DeviceRings::objects)> objects;
};
struct LowLevelTargets {
  Numbered<decltype(DeviceRings::lowlevel_status)> lowlevel_status;
  Numbered<decltype(DeviceRings::lowlevel_errors)> lowlevel_errors;
};
using GpsRouterT = GpsRouter<GpsTargets>;
using ImuRouterT = ImuRouter<ImuTargets>;
using LidarRouterT = LidarRouter<LidarTargets>;
using LowLevelRouterT = LowLevelRouter<LowLevelTargets>;

enum class Phase : std::uint8_t { starting, streaming };

std::unique_ptr<StreamLink> serial(const char* name, const std::string& path, int baud,
                                   bool exclusive) {
  const SerialSettings s{path, baud, exclusive};
  return std::make_unique<StreamLink>(
      name, [s](std::string& e) { return open_serial_port(s, e); }, BackoffParams{});
}

}  // namespace

// One device: its link, its start-up and its reader, run on one thread.
struct DeviceSlot {
  const char* name = "";
  ReaderDevice which = ReaderDevice::gps;
  std::unique_ptr<StreamLink> link;
  std::function<std::string()> start_up;
  std::function<void()> begin_stream;  // after a start-up succeeded: parser reset, marker
  std::function<void(const std::atomic<bool>&)> step;  // one reader step
  const ipc::Seqlock<ReaderStatus>* status = nullptr;
  std::atomic<std::uint8_t> phase{static_cast<std::uint8_t>(Phase::starting)};
  std::atomic<std::uint64_t> restarts{0};
  std::unique_ptr<ReaderThread> thread;

  // The thread's body: read; after a reconnect run the start-up again (a re-plugged receiver
  // or a reconnected Lux has lost its set-up), and close the link if it fails so the link's
  // back-off retries the whole thing.
  void run(const std::atomic<bool>& stop) {
    std::uint64_t opens = link->counters().opens;
    while (!stop.load(std::memory_order_relaxed)) {
      step(stop);
      if (link->counters().opens == opens) continue;
      phase.store(static_cast<std::uint8_t>(Phase::starting));
      restarts.fetch_add(1);
      if (start_up().empty()) {
        begin_stream();
        phase.store(static_cast<std::uint8_t>(Phase::streaming));
      } else {
        link->close();
      }
      opens = link->counters().opens;
    }
  }
};

struct DeviceThreads::Impl {
  DeviceSettings settings;
  nmea::Parser gps_parser;
  nmea::GpsEpochAssembler epochs;
  xsens::XsensDeviceSetup imu_setup;
  xsens::XsensParser imu_parser;
  ibeo::IbeoParser lidar_parser;
  ibeo::ScanFrequency scan_frequency;
  lowlevel::Parser lowlevel_parser;
  std::array<DeviceSlot, msg::kDeviceCount> slots;
  std::unique_ptr<xsens::XsensConfigurator> configurator;
  GpsTargets gps_targets;
  ImuTargets imu_targets;
  LidarTargets lidar_targets;
  LowLevelTargets lowlevel_targets;
  std::unique_ptr<DeviceReader<nmea::Parser, GpsRouterT>> gps_reader;
  std::unique_ptr<DeviceReader<xsens::XsensParser, ImuRouterT>> imu_reader;
  std::unique_ptr<DeviceReader<ibeo::IbeoParser, LidarRouterT>> lidar_reader;
  std::unique_ptr<DeviceReader<lowlevel::Parser, LowLevelRouterT>> lowlevel_reader;
  std::unique_ptr<StreamLink> writer_link;
  std::unique_ptr<LowLevelWriter<16>> writer;
  std::unique_ptr<ReaderThread> writer_thread;

  explicit Impl(const DeviceSettings& s)
      : settings(s),
        gps_parser(s.nmea),
        imu_setup(xsens::make_device_setup(s.xsens)),
        imu_parser(xsens::make_parser_config(s.xsens)),
        lidar_parser(static_cast<std::size_t>(s.ibeo.max_payload_bytes)) {
    check_ibeo_params(s.ibeo);
    scan_frequency = *scan_frequency_from_hz(s.ibeo.scan_frequency_hz);
  }
};

DeviceThreads::DeviceThreads(const DeviceSettings& s, RunRings* run)
    : impl_(std::make_unique<Impl>(s)), rings_(std::make_unique<DeviceRings>()) {
  Impl& m = *impl_;
  const DeviceEndpoints& e = s.endpoints;
  const int timeout_ms = s.readers.read_timeout_ms;
  DeviceRings* rings = rings_.get();
  const auto drops = [run](msg::Device d) {
    return DropToEvents{run ? &run->device_events[static_cast<std::size_t>(d)] : nullptr};
  };
  const auto tee = [run](msg::Device d) { return run ? &run->tee(d) : nullptr; };
  using S = msg::RunStream;
  m.gps_targets = {{&rings->gps, S::gps, drops(msg::Device::gps)}};
  m.imu_targets = {{&rings->imu, S::imu, drops(msg::Device::imu)}};
  m.lidar_targets = {{&rings->scans, S::scans, drops(msg::Device::lidar)},
                     {&rings->objects, S::objects, drops(msg::Device::lidar)}};
  m.lowlevel_targets = {
      {&rings->lowlevel_status, S::lowlevel_status, drops(msg::Device::lowlevel)},
      {&rings->lowlevel_errors, S::lowlevel_errors, drops(msg::Device::lowlevel)}};

  DeviceSlot& gps = m.slots[static_cast<std::size_t>(msg::Device::gps)];
  gps.name = "gps";
  gps.which = ReaderDevice::gps;
  gps.link = serial("gps", e.gps_path, e.gps_baud, true);
  m.gps_reader = std::make_unique<DeviceReader<nmea::Parser, GpsRouterT>>(
      *gps.link, m.gps_parser, GpsRouterT{&m.gps_targets, &m.epochs}, timeout_ms,
      tee(msg::Device::gps));
  gps.begin_stream = [&m] {
    m.epochs.reset();
    m.gps_reader->start_stream(rt::monotonic_now_ns());
  };
  gps.start_up = [&m, &gps] {
    const LinkParams& l = m.settings.links;
    const int reply_ms = ms(l.gps_reply_timeout_s);
    MtkConfigureResult r = configure_mtk_rate_blocking(
        *gps.link, m.gps_parser, l.gps_fix_interval_ms, reply_ms, l.gps_attempts);
    if (r.ok) {
      r = configure_mtk_sentences_blocking(*gps.link, m.gps_parser, epoch_sentence_rates(),
                                           reply_ms, l.gps_attempts);
    }
    return r.error;
  };
  gps.step = [&m](const std::atomic<bool>&) { m.gps_reader->step_blocking(); };
  gps.status = &m.gps_reader->status_cell();

  DeviceSlot& imu = m.slots[static_cast<std::size_t>(msg::Device::imu)];
  imu.name = "imu";
  imu.which = ReaderDevice::imu;
  imu.link = serial("imu", e.imu_path, e.imu_baud, true);
  m.configurator = std::make_unique<xsens::XsensConfigurator>(
      m.imu_setup, xsens::make_timing(s.xsens), imu.link->name());
  m.imu_reader = std::make_unique<DeviceReader<xsens::XsensParser, ImuRouterT>>(
      *imu.link, m.imu_parser, ImuRouterT{&m.imu_targets}, timeout_ms, tee(msg::Device::imu));
  imu.begin_stream = [&m] { m.imu_reader->start_stream(rt::monotonic_now_ns()); };
  imu.start_up = [&m, &imu] {
    return configure_xsens_blocking(*imu.link, m.imu_parser, *m.configurator, m.imu_setup).error;
  };
  imu.step = [&m](const std::atomic<bool>&) { m.imu_reader->step_blocking(); };
  imu.status = &m.imu_reader->status_cell();

  DeviceSlot& lidar = m.slots[static_cast<std::size_t>(msg::Device::lidar)];
  lidar.name = "lidar";
  lidar.which = ReaderDevice::lidar;
  const TcpSettings tcp{e.lidar_host, e.lidar_port, 1000};
  lidar.link = std::make_unique<StreamLink>(
      "lidar", [tcp](std::string& err) { return connect_tcp(tcp, err); }, BackoffParams{});
  m.lidar_reader = std::make_unique<DeviceReader<ibeo::IbeoParser, LidarRouterT>>(
      *lidar.link, m.lidar_parser, LidarRouterT{&m.lidar_targets}, timeout_ms,
      tee(msg::Device::lidar));
  lidar.begin_stream = [&m] { m.lidar_reader->start_stream(rt::monotonic_now_ns()); };
  lidar.start_up = [&m, &lidar] {
    return start_ibeo_blocking(*lidar.link, m.lidar_parser, m.scan_frequency,
                               ms(m.settings.ibeo.reply_timeout_s), m.settings.ibeo.attempts)
        .error;
  };
  lidar.step = [&m](const std::atomic<bool>&) { m.lidar_reader->step_blocking(); };
  lidar.status = &m.lidar_reader->status_cell();

  // The board's reader and writer each hold their own descriptor of the port (StreamLink is
  // one thread's), so neither may take it exclusively: the other must be able to reopen it.
  DeviceSlot& ll = m.slots[static_cast<std::size_t>(msg::Device::lowlevel)];
  ll.name = "lowlevel";
  ll.which = ReaderDevice::lowlevel;
  ll.link = serial("lowlevel", e.lowlevel_path, e.lowlevel_baud, false);
  m.writer_link = serial("lowlevel", e.lowlevel_path, e.lowlevel_baud, false);
  m.lowlevel_reader = std::make_unique<DeviceReader<lowlevel::Parser, LowLevelRouterT>>(
      *ll.link, m.lowlevel_parser, LowLevelRouterT{&m.lowlevel_targets}, timeout_ms,
      tee(msg::Device::lowlevel));
  ll.begin_stream = [&m] { m.lowlevel_reader->start_stream(rt::monotonic_now_ns()); };
  ll.start_up = [] { return std::string(); };
  ll.step = [&m](const std::atomic<bool>&) { m.lowlevel_reader->step_blocking(); };
  ll.status = &m.lowlevel_reader->status_cell();
  const SendPolicyConfig policy{std::llround(s.writer_stale_after_s * 1e9),
                                std::llround(s.lowlevel.command_period_s * 1e9)};
  m.writer =
      std::make_unique<LowLevelWriter<16>>(rings->commands, *m.writer_link, wake_, policy,
                                           ms(s.lowlevel.command_period_s), s.latency_from_cycle);
}

DeviceThreads::~DeviceThreads() {
  stop();
}

std::string DeviceThreads::open_or_refuse_blocking() {
  for (DeviceSlot& d : impl_->slots) {
    if (!d.link->open_blocking())
      return d.link->last_error().rfind(d.name, 0) == 0
                 ? d.link->last_error()
                 : std::string(d.name) + ": " + d.link->last_error();
  }
  if (!impl_->writer_link->open_blocking()) {
    return "lowlevel (writer): " + impl_->writer_link->last_error();
  }
  return "";
}

std::string DeviceThreads::start_blocking() {
  Impl& m = *impl_;
  const auto stack = static_cast<std::size_t>(m.settings.readers.stack_kib) * 1024;
  for (DeviceSlot& d : m.slots) {
    d.thread = std::make_unique<ReaderThread>(
        std::string(d.name) + "-reader",
        reader_thread_config(m.settings.readers, d.which, m.settings.require_rt), stack,
        [&d] {
          std::string error = d.start_up();
          if (error.empty()) d.begin_stream();
          if (error.empty()) d.phase.store(static_cast<std::uint8_t>(Phase::streaming));
          return error;
        },
        [&d](const std::atomic<bool>& stop) { d.run(stop); });
  }
  m.writer_thread = std::make_unique<ReaderThread>(
      "lowlevel-writer",
      reader_thread_config(m.settings.readers, ReaderDevice::lowlevel, m.settings.require_rt),
      stack, [] { return std::string(); },
      [&m](const std::atomic<bool>& stop) { m.writer->run_blocking(stop); });
  const int wait_ms = ms(m.settings.startup_timeout_s);
  for (DeviceSlot& d : m.slots) {
    const auto started = d.thread->wait_started_blocking(wait_ms);
    if (!started) {
      return std::string(d.name) + ": start-up not finished within " +
             std::to_string(m.settings.startup_timeout_s) + " s";
    }
    if (!started->empty()) return *started;
  }
  const auto writer = m.writer_thread->wait_started_blocking(wait_ms);
  if (writer && !writer->empty()) return *writer;
  return "";
}

void DeviceThreads::stop() {
  for (DeviceSlot& d : impl_->slots) d.thread.reset();
  impl_->writer_thread.reset();
}

msg::DeviceHealth DeviceThreads::link_health_rt(msg::Device device) const noexcept {
  const DeviceSlot& d = impl_->slots[static_cast<std::size_t>(device)];
  if (d.phase.load(std::memory_order_relaxed) == static_cast<std::uint8_t>(Phase::starting)) {
    return d.restarts.load(std::memory_order_relaxed) == 0 ? msg::DeviceHealth::starting
                                                           : msg::DeviceHealth::lost;
  }
  ReaderStatus s;
  if (d.status->never_written()) return msg::DeviceHealth::streaming;  // just started
  if (!d.status->try_load(s)) return msg::DeviceHealth::streaming;     // a store in progress
  return s.state == LinkState::open ? msg::DeviceHealth::streaming : msg::DeviceHealth::lost;
}

std::array<DeviceReport, msg::kDeviceCount> DeviceThreads::reports() const {
  std::array<DeviceReport, msg::kDeviceCount> out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    const DeviceSlot& d = impl_->slots[i];
    out[i].name = d.name;
    (void)d.status->try_load(out[i].status);
    out[i].restarts = d.restarts.load();
  }
  return out;
}

const LowLevelWriterCounters& DeviceThreads::writer_counters() const {
  return impl_->writer->counters();
}

const WriterLatency& DeviceThreads::writer_latency() const {
  return impl_->writer->latency();
}

}  // namespace fsae::car
