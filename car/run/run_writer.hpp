#pragma once
// A run directory (<root>/<YYYYmmdd-HHMMSS>-<pid>/) and the one non-RT thread that fills it:
//   config.toml            the effective config (Loader::print), written at creation
//   maps/                  every map offered (by generation) and the recordings
//   captures/<device>.cap  each device's reads (capture format v2, its set-up in the header)
//   cycles.bin, events.bin the loop's CycleRecords and RunEvents (msg/cycle_record.hpp)
//   summary.json           at exit (written by the caller: the exit report plus totals())
// The producers (readers, loop) push into RunRings and never wait; this thread drains them
// every poll. Past max_mb it stops recording with one named warning and keeps draining, so
// the car keeps driving and nothing upstream fills.

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "car/run/run_rings.hpp"
#include "drivers/capture/capture_format.hpp"

namespace fsae::car {

struct RunSettings {
  std::filesystem::path root;
  double max_mb = 0;
  std::string config_toml;
  std::array<std::string, msg::kDeviceCount> setup_toml;  // msg::Device order
  double poll_s = 0.05;
};

struct RunTotals {
  std::uint64_t bytes_written = 0;
  std::uint64_t cycles_written = 0, events_written = 0, capture_records_written = 0;
  std::array<std::uint64_t, msg::kDeviceCount> capture_dropped{};  // ring full: not captured
  std::uint64_t cycles_dropped = 0, events_dropped = 0;
  std::uint64_t not_written_after_cap = 0;  // records drained after the cap was reached
  bool capped = false;
  double seconds = 0;  // from creation to stop
};

inline constexpr const char* kDeviceFileNames[msg::kDeviceCount] = {"gps", "imu", "lidar",
                                                                    "lowlevel"};

class RunWriter {
 public:
  using Log = std::function<void(const std::string&)>;
  // Creates the directory and its files (allocates, I/O). Throws std::runtime_error naming
  // the path that could not be made.
  RunWriter(const RunSettings& settings, RunRings& rings, Log warn);
  ~RunWriter();
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  [[nodiscard]] const std::filesystem::path& dir() const noexcept { return dir_; }
  void start();          // the writer thread
  void stop_blocking();  // drains what is queued, flushes, joins (idempotent)
  // Drains every ring once on the caller's thread (the thread's body; tests call it).
  void drain_once();
  [[nodiscard]] RunTotals totals() const;

 private:
  bool budget(std::uint64_t bytes);  // false once the cap is reached (warns once)

  RunSettings settings_;
  RunRings& rings_;
  Log warn_;
  std::filesystem::path dir_;
  std::uint64_t cap_bytes_ = 0;
  std::array<std::unique_ptr<drivers::CaptureWriter>, msg::kDeviceCount> captures_;
  std::array<std::int64_t, msg::kDeviceCount> chunk_rx_{};  // record being reassembled
  std::array<std::uint32_t, msg::kDeviceCount> chunk_left_{};
  std::array<std::vector<std::uint8_t>, msg::kDeviceCount> chunk_buf_;
  CaptureChunk chunk_{};
  msg::CycleRecord cycle_{};
  std::FILE* cycles_ = nullptr;
  std::FILE* events_ = nullptr;
  RunTotals totals_;
  std::int64_t started_ns_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// "<YYYYmmdd-HHMMSS>-<pid>" for now (local time).
std::string run_dir_name();
// Now in local time through strftime's format (at most 127 characters).
std::string local_time_text(const char* format);

}  // namespace fsae::car
