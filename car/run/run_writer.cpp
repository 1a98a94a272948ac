#include "car/run/run_writer.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <stdexcept>

namespace fsae::car {
namespace {

namespace fs = std::filesystem;

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::FILE* open_run_file(const fs::path& path, const char (&magic)[8], std::uint32_t version,
                         std::uint32_t record_bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error(path.string() + ": cannot create");
  msg::RunFileHeader h{};
  std::memcpy(h.magic, magic, sizeof h.magic);
  h.version = version;
  h.record_bytes = record_bytes;
  if (std::fwrite(&h, sizeof h, 1, f) != 1) {
    std::fclose(f);
    throw std::runtime_error(path.string() + ": cannot write its header");
  }
  return f;
}

}  // namespace

std::string local_time_text(const char* format) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::localtime_r(&t, &tm);
  char text[128];
  std::strftime(text, sizeof text, format, &tm);
  return text;
}

std::string run_dir_name() {
  return local_time_text("%Y%m%d-%H%M%S") + "-" + std::to_string(::getpid());
}

RunWriter::RunWriter(const RunSettings& settings, RunRings& rings, Log warn)
    : settings_(settings), rings_(rings), warn_(std::move(warn)) {
  dir_ = settings.root / run_dir_name();
  std::error_code ec;
  fs::create_directories(dir_ / "maps", ec);
  if (!ec) fs::create_directories(dir_ / "captures", ec);
  if (ec)
    throw std::runtime_error(dir_.string() + ": cannot create run directory: " + ec.message());
  {
    std::ofstream config(dir_ / "config.toml");
    config << settings.config_toml;
    if (!config) throw std::runtime_error((dir_ / "config.toml").string() + ": cannot write");
  }
  cap_bytes_ = static_cast<std::uint64_t>(settings.max_mb * 1e6);
  totals_.bytes_written = settings.config_toml.size();
  for (std::size_t d = 0; d < msg::kDeviceCount; ++d) {
    captures_[d] = std::make_unique<drivers::CaptureWriter>(
        dir_ / "captures" / (std::string(kDeviceFileNames[d]) + ".cap"), kDeviceFileNames[d],
        settings.setup_toml[d]);
    chunk_buf_[d].reserve(64 * 1024);
  }
  cycles_ = open_run_file(dir_ / "cycles.bin", msg::kCyclesMagic, msg::CycleRecord::kVersion,
                          sizeof(msg::CycleRecord));
  events_ = open_run_file(dir_ / "events.bin", msg::kEventsMagic, msg::RunEvent::kVersion,
                          sizeof(msg::RunEvent));
  started_ns_ = now_ns();
}

RunWriter::~RunWriter() {
  stop_blocking();
  if (cycles_ != nullptr) std::fclose(cycles_);
  if (events_ != nullptr) std::fclose(events_);
}

void RunWriter::start() {
  thread_ = std::thread([this] {
    const auto poll = std::chrono::nanoseconds(std::llround(settings_.poll_s * 1e9));
    while (!stop_.load()) {
      drain_once();
      std::this_thread::sleep_for(poll);
    }
  });
}

void RunWriter::stop_blocking() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  drain_once();  // and flushes; twice, for the cycles pushed while the first one drained
  drain_once();
  totals_.seconds = static_cast<double>(now_ns() - started_ns_) * 1e-9;
}

bool RunWriter::budget(std::uint64_t bytes) {
  if (totals_.capped) {
    ++totals_.not_written_after_cap;
    return false;
  }
  if (totals_.bytes_written + bytes > cap_bytes_) {
    totals_.capped = true;
    ++totals_.not_written_after_cap;
    warn_("run directory cap of " + std::to_string(std::llround(settings_.max_mb)) +
          " MB reached: recording stopped; the car keeps driving (" + dir_.string() + ")");
    return false;
  }
  totals_.bytes_written += bytes;
  return true;
}

void RunWriter::drain_once() {
  // The cycles to write this time are those already pushed now: each consumed only bytes its
  // reader had teed before, so their captures are in the rings drained next. A cycle pushed
  // during this drain waits for the next one, or a kill between the files' flushes could leave
  // a cycle on disk whose input is not (fsae-replay: its last cycle differed).
  const std::size_t cycles_ready = rings_.cycles.size_approx();
  // Captures: chunks reassembled into whole records (a record is pushed all or none).
  const auto drain = [this](auto& ring, std::size_t d) {
    while (ring.try_pop(chunk_)) {
      if (chunk_.first != 0) {
        chunk_rx_[d] = chunk_.rx_time_ns;
        chunk_left_[d] = chunk_.record_bytes;
        chunk_buf_[d].clear();
      }
      chunk_buf_[d].insert(chunk_buf_[d].end(), chunk_.bytes.begin(),
                           chunk_.bytes.begin() + chunk_.chunk_bytes);
      chunk_left_[d] -= std::min(chunk_left_[d], chunk_.chunk_bytes);
      if (chunk_left_[d] == 0 && budget(12 + chunk_buf_[d].size())) {
        if (captures_[d]->append(chunk_rx_[d], chunk_buf_[d])) ++totals_.capture_records_written;
      }
    }
  };
  drain(rings_.gps_capture, 0);
  drain(rings_.imu_capture, 1);
  drain(rings_.lidar_capture, 2);
  drain(rings_.lowlevel_capture, 3);
  msg::RunEvent e;
  const auto events = [&](auto& ring) {
    while (ring.try_pop(e)) {
      if (budget(sizeof e) && std::fwrite(&e, sizeof e, 1, events_) == 1) ++totals_.events_written;
    }
  };
  for (auto& ring : rings_.device_events) events(ring);
  events(rings_.loop_events);
  for (std::size_t k = 0; k < cycles_ready && rings_.cycles.try_pop(cycle_); ++k) {
    if (budget(sizeof(msg::CycleRecord)) &&
        std::fwrite(&cycle_, sizeof(msg::CycleRecord), 1, cycles_) == 1) {
      ++totals_.cycles_written;
    }
  }
  // To the kernel at every drain, captures before the logs: a killed fsae-control (the runs
  // that matter most) leaves a run directory that replays to within one poll of its death,
  // and no cycle on disk consumed bytes the captures lack.
  for (auto& c : captures_) {
    if (c) c->flush();
  }
  std::fflush(events_);
  std::fflush(cycles_);
}

RunTotals RunWriter::totals() const {
  RunTotals t = totals_;
  t.capture_dropped = {rings_.gps_tee.dropped(), rings_.imu_tee.dropped(),
                       rings_.lidar_tee.dropped(), rings_.lowlevel_tee.dropped()};
  t.cycles_dropped = rings_.cycles.drops();
  t.events_dropped = rings_.loop_events.drops();
  for (const auto& r : rings_.device_events) t.events_dropped += r.drops();
  return t;
}

}  // namespace fsae::car
