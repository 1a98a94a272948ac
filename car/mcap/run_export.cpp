#include "car/mcap/run_export.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "car/app/control_job.hpp"
#include "car/mcap/foxglove_json.hpp"
#include "car/mcap/run_text.hpp"
#include "car/replay/replay_streams.hpp"
#include "car/run/run_files.hpp"
#include "car/run/run_writer.hpp"
#include "control/map/geojson.hpp"
#include "drivers/ibeo/ibeo_params.hpp"

namespace fsae::mcap {
namespace {

namespace fs = std::filesystem;
constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::max();

enum Topic : std::size_t {
  gps_fix,
  estimate_fix,
  estimate_pose,
  cycle_topic,
  map_topic,
  lidar_points,
  events_topic,
  tf_topic,
  raw0,  // then one per msg::Device, in its order
  topic_count = raw0 + msg::kDeviceCount,
};
constexpr const char* kTopics[raw0] = {"/gps/fix", "/estimate/fix", "/estimate/pose", "/cycle",
                                       "/map",     "/lidar/points", "/events",        "/tf"};
constexpr Schema kTopicSchema[raw0] = {
    Schema::location_fix, Schema::location_fix, Schema::pose_in_frame, Schema::cycle,
    Schema::geojson,      Schema::point_cloud,  Schema::log,           Schema::frame_transform};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint64_t dir_bytes(const fs::path& dir) {
  std::uint64_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) n += e.file_size();
  }
  return n;
}

// A log or capture that ends inside a record (power lost, a killed writer).
// The run's [vehicle] from its config.toml, loaded with every section fsae-control binds (as
// fsae-replay does), so a config of another build is named, not half read.
config::VehicleGeometry run_vehicle(const fs::path& dir) {
  config::Loader loader;
  rt::LoopParams loop{};
  car::LoopOnlyParams loop_only{};
  car::JobSettings job{};
  car::bind_control_sections(loader, loop, loop_only, job, true);
  loader.load_file(dir / "config.toml");
  return job.cycle.vehicle;
}

void refuse_partial(const fs::path& file, const std::string& detail, const ExportParams& p,
                    ExportResult& r) {
  if (!p.allow_partial) {
    throw std::runtime_error(file.string() + ": ends inside a record" + detail +
                             ": the run was cut short; set tools.mcap.allow_partial=true to "
                             "export its whole records");
  }
  r.cut_short.push_back(file.string());
}
std::string part_bytes(std::uint64_t n) {
  return " (" + std::to_string(n) + " bytes of a part record)";
}

// One capture's records, one ahead (the merge needs the next time before writing it).
struct RawSource {
  explicit RawSource(const fs::path& file) : reader(file) { advance(); }
  void advance() {
    std::span<const std::uint8_t> b;
    have = reader.next(rx_ns, b);
    if (have) bytes.assign(b.begin(), b.end());
  }
  [[nodiscard]] std::int64_t next_ns() const { return have ? rx_ns : kNever; }
  drivers::CaptureReader reader;
  std::vector<std::uint8_t> bytes;
  std::int64_t rx_ns = 0;
  bool have = false;
};

class Exporter {
 public:
  Exporter(const fs::path& run_dir, Writer& w, const ExportParams& p, ExportResult& r)
      : dir_(run_dir), w_(w), p_(p), r_(r) {}

  void run() {
    // A killed fsae-control can leave a log without even its header (nothing flushed yet):
    // allowed, that log is empty.
    if (!headless(dir_ / "cycles.bin")) cycles_ = car::read_cycle_log(dir_ / "cycles.bin");
    if (!headless(dir_ / "events.bin")) events_ = car::read_event_log(dir_ / "events.bin");
    if (cycles_.partial_bytes > 0) {
      refuse_partial(dir_ / "cycles.bin", part_bytes(cycles_.partial_bytes), p_, r_);
    }
    if (events_.partial_bytes > 0) {
      refuse_partial(dir_ / "events.bin", part_bytes(events_.partial_bytes), p_, r_);
    }
    datum_ = find_datum(dir_, events_);
    if (datum_) frame_.emplace(datum_->at);
    r_.datum_known = datum_.has_value();
    vehicle_ = run_vehicle(dir_);
    decoded_ = car::open_replay_streams(dir_);  // every message decoded: no ring drops applied
    layers_ = lidar_layers();
    for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
      raw_[d] = std::make_unique<RawSource>(capture(d));
    }
    declare();
    merge();
    for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
      if (raw_[d]->reader.summary().truncated) {
        refuse_partial(capture(d), "", p_, r_);
      }
    }
    r_.cycles = cycles_.cycles.size();
    r_.events = events_.events.size();
  }

 private:
  [[nodiscard]] bool headless(const fs::path& log) {
    std::error_code ec;
    const std::uintmax_t n = fs::file_size(log, ec);
    if (ec || n >= sizeof(msg::RunFileHeader) || !p_.allow_partial)
      return false;  // the reader names it
    r_.cut_short.push_back(log.string());
    return true;
  }
  [[nodiscard]] fs::path capture(std::size_t d) const {
    return dir_ / "captures" / (std::string(car::kDeviceFileNames[d]) + ".cap");
  }

  // The lidar's beam elevations from its capture's set-up (the device's own [drivers.ibeo]).
  drivers::ibeo::LayerTable lidar_layers() {
    const auto lidar = static_cast<std::size_t>(msg::Device::lidar);
    const drivers::CaptureSummary h = drivers::read_capture_header(capture(lidar));
    drivers::ibeo::IbeoParams ibeo{};
    config::Loader loader;
    loader.bind(drivers::ibeo::ibeo_section(), ibeo);
    loader.load_string(h.setup_toml, capture(lidar).string() + " (set-up)");
    return drivers::ibeo::make_layer_table(ibeo);
  }

  void declare() {
    std::array<std::uint16_t, kSchemaCount> schema{};
    for (std::size_t s = 0; s < kSchemaCount; ++s) {
      const std::string text = schema_text(static_cast<Schema>(s));
      schema[s] = w_.add_schema(schema_name(static_cast<Schema>(s)), "jsonschema",
                                {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
    }
    for (std::size_t t = 0; t < raw0; ++t) {
      channel_[t] =
          w_.add_channel(schema[static_cast<std::size_t>(kTopicSchema[t])], kTopics[t], "json");
    }
    for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
      const drivers::CaptureSummary& h = raw_[d]->reader.summary();
      channel_[raw0 + d] = w_.add_channel(
          0, std::string("/raw/") + car::kDeviceFileNames[d], "application/octet-stream",
          {{"device", h.device_name},
           {"capture_version", std::to_string(h.version)},
           {"setup_toml", h.setup_toml},
           {"records", "each message is one read's bytes; an empty one: the stream starts here"}});
    }
    const fs::path summary = dir_ / "summary.json";
    std::map<std::string, std::string> run = {
        {"run_dir", fs::absolute(dir_).lexically_normal().filename().string()},
        {"config.toml", read_text(dir_ / "config.toml")},
        {"summary.json",
         fs::exists(summary) ? read_text(summary) : "(missing: the run did not end cleanly)"},
        {"clock", "log_time: CLOCK_MONOTONIC ns of the car PC, as the run recorded it"}};
    if (datum_) {
      char b[96];
      std::snprintf(b, sizeof b, "%.9f %.9f %.3f", datum_->at.lat_deg, datum_->at.lon_deg,
                    datum_->at.alt_m);
      run["datum_lat_lon_alt"] = b;
    }
    w_.add_metadata("run", run);
  }

  void put(Topic t, std::int64_t t_ns, const std::string& json) {
    const auto ns = static_cast<std::uint64_t>(std::max<std::int64_t>(0, t_ns));
    w_.write(channel_[t], ns, ns,
             {reinterpret_cast<const std::uint8_t*>(json.data()), json.size()});
  }

  [[nodiscard]] std::int64_t gps_next() {
    auto& q = decoded_->to.gps.items;
    while (q.empty() && decoded_->gps->pump()) {
    }
    return q.empty() ? kNever : q.front().rx_time_ns;
  }
  [[nodiscard]] std::int64_t scan_next() {
    auto& q = decoded_->to.scans.items;
    while (q.empty() && decoded_->lidar->pump()) decoded_->to.objects.items.clear();
    return q.empty() ? kNever : q.front().rx_time_ns;
  }
  [[nodiscard]] std::int64_t cycle_next() const {
    return next_cycle_ < cycles_.cycles.size() ? cycles_.cycles[next_cycle_].release_ns : kNever;
  }
  // An event is placed at its cycle's release (a reader's drop, cycle 0, at the last time seen).
  [[nodiscard]] std::int64_t event_next() {
    if (next_event_ >= events_.events.size()) return kNever;
    const std::uint64_t c = events_.events[next_event_].cycle;
    const auto& v = cycles_.cycles;
    const auto it =
        std::lower_bound(v.begin(), v.end(), c,
                         [](const msg::CycleRecord& r, std::uint64_t n) { return r.cycle < n; });
    if (c != 0 && it != v.end() && it->cycle == c) event_ns_ = it->release_ns;
    return event_ns_;
  }

  void emit_cycle() {
    const msg::CycleRecord& c = cycles_.cycles[next_cycle_++];
    gps_taken_ += c.consumed[static_cast<std::size_t>(msg::RunStream::gps)];
    // Compass heading (clockwise from north) to a yaw about up from east.
    const double yaw = std::numbers::pi / 2 - c.heading_rad;
    put(estimate_pose, c.release_ns, pose_json(c.release_ns, "run_enu", c.east_m, c.north_m, yaw));
    if (next_cycle_ == 1) {  // the lidar's mount, fixed: once, from [vehicle]
      put(tf_topic, c.release_ns,
          frame_transform_json(c.release_ns, "car", "lidar", vehicle_.lidar_from_antenna_x_m(),
                               vehicle_.lidar_from_antenna_y_m(), vehicle_.lidar_z_m, 0));
    }
    put(tf_topic, c.release_ns,
        frame_transform_json(c.release_ns, "run_enu", "car", c.east_m, c.north_m, 0, yaw));
    put(cycle_topic, c.release_ns, cycle_json(c));
    if (frame_ && gps_taken_ > datum_->epoch_index) {  // the loop's frame exists from here
      const estimation::Geodetic g = frame_->to_geodetic({c.east_m, c.north_m, 0});
      put(estimate_fix, c.release_ns,
          location_fix_json(c.release_ns, "car", Fix{g.lat_deg, g.lon_deg, g.alt_m, false, 0}));
    }
  }

  void emit_event(std::int64_t t_ns) {
    const msg::RunEvent& e = events_.events[next_event_++];
    put(events_topic, t_ns,
        log_json(t_ns, event_is_warning(e) ? LogLevel::warning : LogLevel::info, "fsae-control",
                 describe_event(e)));
    if (e.kind != static_cast<std::uint32_t>(msg::RunEventKind::map_offer)) return;
    auto map = std::make_unique<msg::Map>();
    car::read_offered_map(dir_, e.generation, *map);
    std::string geojson;
    const control::map::Status s = control::map::format_geojson(*map, geojson);
    if (s.ok()) {
      put(map_topic, t_ns, geojson_json(geojson));
    } else {  // a map that failed validation was offered too: say so rather than drop it
      put(events_topic, t_ns,
          log_json(t_ns, LogLevel::error, "fsae-mcap",
                   "map offer " + std::to_string(e.generation) + " has no GeoJSON: " + s.error));
    }
  }

  void merge() {
    for (;;) {
      std::array<std::int64_t, msg::kDeviceCount + 4> next{};
      for (std::size_t d = 0; d < msg::kDeviceCount; ++d) next[d] = raw_[d]->next_ns();
      next[msg::kDeviceCount] = gps_next();
      next[msg::kDeviceCount + 1] = scan_next();
      next[msg::kDeviceCount + 2] = cycle_next();
      next[msg::kDeviceCount + 3] = event_next();
      const auto k =
          static_cast<std::size_t>(std::min_element(next.begin(), next.end()) - next.begin());
      const std::int64_t t = next[k];
      if (t == kNever) return;
      if (k < msg::kDeviceCount) {
        RawSource& s = *raw_[k];
        w_.write(channel_[raw0 + k], static_cast<std::uint64_t>(std::max<std::int64_t>(0, t)),
                 static_cast<std::uint64_t>(std::max<std::int64_t>(0, t)), s.bytes);
        s.advance();
      } else if (k == msg::kDeviceCount) {
        const drivers::nmea::GpsEpoch e = decoded_->to.gps.items.front();
        decoded_->to.gps.items.pop_front();
        if (e.has_position) {
          put(gps_fix, t,
              location_fix_json(
                  t, "gps",
                  Fix{e.lat_deg, e.lon_deg, e.has_alt ? e.alt_m : 0.0, e.has_sigma, e.sigma_m}));
        }
      } else if (k == msg::kDeviceCount + 1) {
        put(lidar_points, t,
            point_cloud_json(decoded_->to.scans.items.front(), layers_, r_.points_skipped));
        decoded_->to.scans.items.pop_front();
      } else if (k == msg::kDeviceCount + 2) {
        emit_cycle();
      } else {
        emit_event(t);
      }
    }
  }

  fs::path dir_;
  Writer& w_;
  const ExportParams& p_;
  ExportResult& r_;
  car::CycleLog cycles_;
  car::EventLog events_;
  std::optional<RunDatum> datum_;
  std::optional<estimation::GeoFrame> frame_;
  std::unique_ptr<car::ReplayStreams> decoded_;
  drivers::ibeo::LayerTable layers_{};
  config::VehicleGeometry vehicle_{};
  std::array<std::unique_ptr<RawSource>, msg::kDeviceCount> raw_;
  std::array<std::uint16_t, topic_count> channel_{};
  std::size_t next_cycle_ = 0, next_event_ = 0;
  std::uint64_t gps_taken_ = 0;
  std::int64_t event_ns_ = 0;
};

}  // namespace

const config::Section<ExportParams>& export_section() {
  using namespace config;
  static const Section<ExportParams> section{
      "tools.mcap",
      {integer("chunk_kib", &ExportParams::chunk_kib, "KiB", 1, 1 << 20, 1024,
               "A chunk closes once its records reach this size"),
       flag("allow_partial", &ExportParams::allow_partial, false,
            "Export a run cut short, leaving out the part record at the end of a log or capture")}};
  return section;
}

ExportResult export_run(const fs::path& run_dir, const fs::path& out, const ExportParams& params,
                        const std::function<void(const ChunkInfo&)>& on_chunk) {
  if (!fs::is_directory(run_dir)) {
    throw std::runtime_error(run_dir.string() + ": no such directory");
  }
  if (!fs::exists(run_dir / "config.toml")) {
    throw std::runtime_error(run_dir.string() +
                             ": no config.toml (not an fsae-control run directory)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  ExportResult r;
  WriterOptions o;
  o.chunk_bytes = static_cast<std::size_t>(params.chunk_kib) * 1024;
  Writer w(out, o);
  w.on_chunk = on_chunk;
  Exporter(run_dir, w, params, r).run();
  r.totals = w.finish();
  r.run_dir_bytes = dir_bytes(run_dir);
  for (std::size_t t = 0; t < topic_count; ++t) {
    const std::string topic =
        t < raw0 ? kTopics[t] : std::string("/raw/") + car::kDeviceFileNames[t - raw0];
    r.topic_messages[topic] = r.totals.channel_messages.at(static_cast<std::uint16_t>(t + 1));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace fsae::mcap
