#include "operator/run_scans.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

#include "car/adapt/sensor_inputs.hpp"
#include "car/replay/replay.hpp"
#include "car/run/run_files.hpp"
#include "drivers/capture/capture_format.hpp"
#include "drivers/ibeo/ibeo_parser.hpp"
#include "estimation/objects/dynamic_fence_posts.hpp"
#include "estimation/road_edges/road_edges.hpp"

namespace fsae::op {

namespace fs = std::filesystem;

struct RunScanIndex {
  struct Record {
    std::uint64_t offset;  // of the capture record the message came whole in
    std::int64_t rx_ns;    // when the lidar reader read it
  };
  struct Pose {
    std::int64_t release_ns;
    double east_m, north_m, heading_rad;
  };
  fs::path dir;
  std::uintmax_t capture_bytes = 0, cycles_bytes = 0;  // as indexed
  std::vector<Record> scans, objects;
  std::vector<Pose> poses;  // one per cycle, by release time
  car::CycleConfig cycle;   // [vehicle], the detectors' sections and the lidar's layers
  std::size_t max_payload_bytes = drivers::ibeo::kDefaultMaxPayloadBytes;
};

namespace {

using Index = RunScanIndex;

fs::path capture_path(const fs::path& dir) {
  return dir / "captures" / "lidar.cap";
}

std::uintmax_t size_or_zero(const fs::path& p) {
  std::error_code ec;
  const std::uintmax_t n = fs::file_size(p, ec);
  return ec ? 0 : n;
}

// Centimetres are far finer than the lidar's spread and keep the scan's JSON short.
double cm(double v_m) {
  return std::round(v_m * 100.0) / 100.0;
}

std::shared_ptr<Index> build_index(const fs::path& dir) {
  auto ix = std::make_shared<Index>();
  ix->dir = dir;
  const fs::path cap = capture_path(dir);
  if (!fs::exists(cap)) {
    throw ScanRequestError(404, "captures/lidar.cap: this run has no lidar capture");
  }
  // Sizes before reading: whatever is appended meanwhile makes the next request rebuild.
  ix->capture_bytes = size_or_zero(cap);
  ix->cycles_bytes = size_or_zero(dir / "cycles.bin");
  try {
    const car::JobSettings job = car::load_run_settings(dir);
    ix->cycle = car::job_cycle_config(job);
    ix->max_payload_bytes = static_cast<std::size_t>(job.devices.ibeo.max_payload_bytes);
    const car::CycleLog log = car::read_cycle_log(dir / "cycles.bin");
    ix->poses.reserve(log.cycles.size());
    for (const msg::CycleRecord& c : log.cycles) {
      ix->poses.push_back({c.release_ns, c.east_m, c.north_m, c.heading_rad});
    }
  } catch (const std::exception& e) {
    throw ScanRequestError(409, e.what());
  }
  // As car/cycle gives the tracker its lidar mount ([vehicle], declared once).
  ix->cycle.objects.lidar_forward_m = ix->cycle.vehicle.lidar_from_antenna_x_m();
  ix->cycle.objects.lidar_left_m = ix->cycle.vehicle.lidar_from_antenna_y_m();
  try {
    drivers::CaptureReader reader(cap);
    if (reader.summary().device_name != "lidar") {
      throw ScanRequestError(422, cap.string() + ": a capture of '" + reader.summary().device_name +
                                      "', expected 'lidar'");
    }
    drivers::ibeo::IbeoParser parser(ix->max_payload_bytes);
    std::int64_t rx_ns = 0;
    std::span<const std::uint8_t> bytes;
    for (std::uint64_t at = reader.offset(); reader.next(rx_ns, bytes); at = reader.offset()) {
      if (bytes.empty()) {  // a stream starts here: as the reader and fsae-replay do
        parser.reset();
        continue;
      }
      parser.feed(bytes, [&](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<M, drivers::ibeo::IbeoScan>) ix->scans.push_back({at, rx_ns});
        if constexpr (std::is_same_v<M, drivers::ibeo::IbeoObjectList>) {
          ix->objects.push_back({at, rx_ns});
        }
      });
    }
  } catch (const ScanRequestError&) {
    throw;
  } catch (const std::exception& e) {  // CaptureReader names the file and the record's offset
    throw ScanRequestError(422, e.what());
  }
  return ix;
}

// The car's pose once it had a message read at t_ns: the first cycle released at or after it.
std::optional<Index::Pose> pose_at(const Index& ix, std::int64_t t_ns) {
  if (ix.poses.empty()) return std::nullopt;
  auto it = std::lower_bound(ix.poses.begin(), ix.poses.end(), t_ns,
                             [](const Index::Pose& p, std::int64_t t) { return p.release_ns < t; });
  if (it == ix.poses.end()) --it;
  if (!std::isfinite(it->east_m) || !std::isfinite(it->north_m) ||
      !std::isfinite(it->heading_rad)) {
    return std::nullopt;
  }
  return *it;
}

// The lidar frame (x forward, y left, from the lidar) to the map's, at a pose of the antenna.
struct Placement {
  Placement(const Index::Pose& p, const config::VehicleGeometry& v)
      : s(std::sin(p.heading_rad)),
        c(std::cos(p.heading_rad)),
        east_m(p.east_m),
        north_m(p.north_m),
        forward_m(v.lidar_from_antenna_x_m()),
        left_m(v.lidar_from_antenna_y_m()) {}
  // Compass heading: forward is (sin h, cos h) in (east, north), left is (-cos h, sin h).
  [[nodiscard]] nlohmann::ordered_json to_map(double x_m, double y_m) const {
    const double f = forward_m + x_m, l = left_m + y_m;
    return nlohmann::ordered_json::array({cm(east_m + f * s - l * c), cm(north_m + f * c + l * s)});
  }
  double s, c, east_m, north_m, forward_m, left_m;
};

// The message of type M in the record at `offset`, to `use(message, rx_ns)`, through a parser
// reset first (each record holds one whole frame: the lidar reader captures frames).
template <class M, class Use>
void decode_at(drivers::CaptureReader& reader, drivers::ibeo::IbeoParser& parser,
               std::uint64_t offset, Use&& use) {
  reader.seek_blocking(offset);
  std::int64_t rx_ns = 0;
  std::span<const std::uint8_t> bytes;
  const std::string where =
      capture_path(fs::path()).string() + ": the record at offset " + std::to_string(offset);
  if (!reader.next(rx_ns, bytes)) throw ScanRequestError(422, where + " is cut short");
  parser.reset();
  bool found = false;
  parser.feed(bytes, [&](const auto& m) {
    if constexpr (std::is_same_v<std::decay_t<decltype(m)>, M>) {
      if (!found) use(m, rx_ns);
      found = true;
    }
  });
  if (!found) throw ScanRequestError(422, where + " no longer decodes to the indexed message");
}

nlohmann::ordered_json edge_json(const estimation::EdgeEstimate& e, double side,
                                 const std::optional<Placement>& at) {
  if (!e.detected_this_scan || !at) return nullptr;
  // Drawn as a stretch along the car around where the detection lay.
  const double y = side * e.distance_m;
  return nlohmann::ordered_json::array(
      {at->to_map(std::max(0.0, e.forward_m - 3.0), y), at->to_map(e.forward_m + 3.0, y)});
}

nlohmann::ordered_json posts_json(const Index& ix, drivers::CaptureReader& reader,
                                  drivers::ibeo::IbeoParser& parser, std::size_t k,
                                  std::size_t& lists, std::size_t& object_points) {
  // The tracker as the car ran it over the object lists of the max_age_s before this scan,
  // up to the next scan (the IBEO sends a scan's objects after it).
  const auto max_age_ns = static_cast<std::int64_t>(ix.cycle.objects.max_age_s * 1e9);
  const std::int64_t from_ns = ix.scans[k].rx_ns - max_age_ns;
  const std::int64_t until_ns =
      k + 1 < ix.scans.size() ? ix.scans[k + 1].rx_ns : std::numeric_limits<std::int64_t>::max();
  auto posts = std::make_unique<estimation::DynamicFencePosts>(ix.cycle.objects);
  std::vector<estimation::ObjectPoint> points(4096);  // as car/cycle's kMaxObjectPoints
  std::int64_t now_ns = ix.scans[k].rx_ns;
  lists = 0;
  object_points = 0;
  for (const Index::Record& r : ix.objects) {
    if (r.rx_ns < from_ns || r.rx_ns >= until_ns) continue;
    ++lists;
    decode_at<drivers::ibeo::IbeoObjectList>(
        reader, parser, r.offset, [&](const drivers::ibeo::IbeoObjectList& l, std::int64_t rx) {
          const std::optional<Index::Pose> p = pose_at(ix, rx);
          if (!p) return;
          const std::size_t n = car::adapt::to_object_points(l, points);
          object_points += n;
          posts->on_objects(rx, {p->east_m, p->north_m, p->heading_rad}, {points.data(), n});
          now_ns = std::max(now_ns, rx);
        });
  }
  posts->age_out(now_ns);
  std::vector<estimation::FencePost> confirmed(estimation::DynamicFencePosts::kCapacity);
  const std::size_t n = posts->confirmed(confirmed);
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back({{"east_m", cm(confirmed[i].east_m)},
                   {"north_m", cm(confirmed[i].north_m)},
                   {"hits", confirmed[i].hits}});
  }
  return out;
}

nlohmann::ordered_json answer(const Index& ix, std::size_t k) {
  drivers::CaptureReader reader(capture_path(ix.dir));
  drivers::ibeo::IbeoParser parser(ix.max_payload_bytes);
  nlohmann::ordered_json out = {{"index", k}, {"count", ix.scans.size()}};
  decode_at<drivers::ibeo::IbeoScan>(
      reader, parser, ix.scans[k].offset,
      [&](const drivers::ibeo::IbeoScan& scan, std::int64_t rx) {
        const std::optional<Index::Pose> p = pose_at(ix, rx);
        std::optional<Placement> at;
        if (p) at.emplace(*p, ix.cycle.vehicle);
        std::vector<estimation::LidarScanPoint> pts(drivers::ibeo::kScanPointCapacity);
        const std::size_t n = car::adapt::to_lidar_points(scan, ix.cycle.lidar_layers, pts);
        // The car's detector on this scan alone, level (cycles.bin has no roll or pitch): the
        // scan's own detection, not the track the car carried into it.
        auto detector = std::make_unique<estimation::RoadEdgeDetector>(ix.cycle.road_edges);
        const estimation::RoadEdges edges = detector->on_scan({rx, 0.0, 0.0, {pts.data(), n}});
        nlohmann::ordered_json points = nlohmann::ordered_json::array();
        for (std::size_t i = 0; at && i < n; ++i)
          points.push_back(at->to_map(pts[i].x_m, pts[i].y_m));
        out["stamp_ns"] = rx;
        out["t_s"] =
            ix.poses.empty() ? 0.0 : static_cast<double>(rx - ix.poses.front().release_ns) * 1e-9;
        out["pose"] = p ? nlohmann::ordered_json{{"east_m", p->east_m},
                                                 {"north_m", p->north_m},
                                                 {"heading_rad", p->heading_rad}}
                        : nlohmann::ordered_json(nullptr);
        out["total_points"] = n;
        out["points"] = std::move(points);
        const auto distance = [](const estimation::EdgeEstimate& e) {
          return e.detected_this_scan ? nlohmann::ordered_json(cm(e.distance_m))
                                      : nlohmann::ordered_json(nullptr);
        };
        out["left_edge_m"] = distance(edges.left);
        out["right_edge_m"] = distance(edges.right);
        out["left_edge"] = edge_json(edges.left, 1.0, at);
        out["right_edge"] = edge_json(edges.right, -1.0, at);
      });
  std::size_t lists = 0, object_points = 0;
  out["posts"] = posts_json(ix, reader, parser, k, lists, object_points);
  out["object_lists"] = lists;  // what the posts came from: lists and their outline points
  out["object_points"] = object_points;
  return out;
}

// Whether a run that has grown since `ix` was built would still answer scan k as `ix` does:
// the capture is written in read order and the log in cycle order, so once the next scan and a
// cycle after it are indexed, nothing appended later changes scan k's points, pose or posts.
bool settled(const RunScanIndex& ix, std::size_t k) {
  return k + 1 < ix.scans.size() && !ix.poses.empty() &&
         ix.poses.back().release_ns >= ix.scans[k + 1].rx_ns;
}

}  // namespace

RunScans::RunScans(std::size_t max_runs) : max_runs_(std::max<std::size_t>(1, max_runs)) {}
RunScans::~RunScans() = default;

std::uint64_t RunScans::builds() const {
  std::lock_guard lock(mutex_);
  return builds_;
}

std::shared_ptr<const RunScanIndex> RunScans::index_for(const fs::path& run_dir,
                                                        std::size_t index) {
  const std::uintmax_t cap = size_or_zero(capture_path(run_dir));
  const std::uintmax_t cycles = size_or_zero(run_dir / "cycles.bin");
  {
    std::lock_guard lock(mutex_);
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if ((*it)->dir != run_dir) continue;
      const bool same = (*it)->capture_bytes == cap && (*it)->cycles_bytes == cycles;
      if (same || settled(**it, index)) {
        cache_.splice(cache_.begin(), cache_, it);
        return cache_.front();
      }
      cache_.erase(it);  // the run grew (still being written): index it again
      break;
    }
  }
  std::shared_ptr<const RunScanIndex> built = build_index(run_dir);  // outside the lock
  std::lock_guard lock(mutex_);
  ++builds_;
  cache_.remove_if([&](const auto& e) { return e->dir == run_dir; });
  cache_.push_front(built);
  while (cache_.size() > max_runs_) cache_.pop_back();
  return built;
}

nlohmann::ordered_json RunScans::scan_blocking(const fs::path& run_dir, std::size_t index) {
  const std::shared_ptr<const RunScanIndex> ix = index_for(run_dir, index);
  if (index >= ix->scans.size()) {
    throw ScanRequestError(404, "index: scan " + std::to_string(index) +
                                    " is out of range; the run has " +
                                    std::to_string(ix->scans.size()) + " scans");
  }
  try {
    return answer(*ix, index);
  } catch (const ScanRequestError&) {
    throw;
  } catch (const std::exception& e) {
    throw ScanRequestError(422, e.what());
  }
}

}  // namespace fsae::op
