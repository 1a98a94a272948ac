#pragma once
// The four device streams of a run, decoded on demand: each capture's records through its
// device's parser (configured from the capture header's set-up, reset at each "stream starts
// here" marker) and router, into per-ring queues that leave out the messages the live rings
// refused (the run's ring_drop events), so each queue holds exactly what the loop drained.

#include <algorithm>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "car/app/device_threads.hpp"
#include "car/run/stream_routers.hpp"
#include "drivers/capture/capture_format.hpp"
#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/xsens/xsens_parser.hpp"
#include "msg/cycle_record.hpp"

namespace fsae::car {

template <class T>
struct ReplayQueue {
  using value_type = T;
  std::deque<T> items;
  std::vector<std::uint64_t> dropped;  // push indices the live ring refused, ascending
  std::uint64_t attempts = 0;

  template <class Fill>
  bool try_push_with(Fill&& fill) {
    const std::uint64_t index = attempts++;
    if (std::binary_search(dropped.begin(), dropped.end(), index)) return false;
    items.emplace_back();
    fill(items.back());
    return true;
  }
  bool try_push(const T& item) {
    return try_push_with([&item](T& slot) { slot = item; });
  }
};

struct ReplayTargets {
  ReplayQueue<decltype(DeviceRings::gps)::value_type> gps;
  ReplayQueue<decltype(DeviceRings::imu)::value_type> imu;
  ReplayQueue<decltype(DeviceRings::scans)::value_type> scans;
  ReplayQueue<decltype(DeviceRings::objects)::value_type> objects;
  ReplayQueue<decltype(DeviceRings::lowlevel_status)::value_type> lowlevel_status;
  ReplayQueue<decltype(DeviceRings::lowlevel_errors)::value_type> lowlevel_errors;
};

// One capture read record by record into its parser and router.
template <class Parser, class Router>
class ReplaySource {
 public:
  ReplaySource(const std::filesystem::path& file, std::unique_ptr<Parser> parser, Router router,
               drivers::nmea::GpsEpochAssembler* epochs = nullptr)
      : reader_(file), parser_(std::move(parser)), router_(router), epochs_(epochs) {}

  // One record; false at the end of the capture.
  bool pump() {
    std::int64_t rx_ns = 0;
    std::span<const std::uint8_t> bytes;
    if (!reader_.next(rx_ns, bytes)) return false;
    if (bytes.empty()) {  // the device's start-up finished here: as the reader did
      parser_->reset();
      if (epochs_ != nullptr) epochs_->reset();
      return true;
    }
    parser_->feed(bytes, [&](const auto& m) { (void)router_(rx_ns, m); });
    return true;
  }
  [[nodiscard]] const drivers::CaptureSummary& summary() const { return reader_.summary(); }

 private:
  drivers::CaptureReader reader_;
  std::unique_ptr<Parser> parser_;
  Router router_;
  drivers::nmea::GpsEpochAssembler* epochs_;
};

struct ReplayStreams {
  ReplayTargets to;
  drivers::nmea::GpsEpochAssembler epochs;
  std::unique_ptr<ReplaySource<drivers::nmea::Parser, GpsRouter<ReplayTargets>>> gps;
  std::unique_ptr<ReplaySource<drivers::xsens::XsensParser, ImuRouter<ReplayTargets>>> imu;
  std::unique_ptr<ReplaySource<drivers::ibeo::IbeoParser, LidarRouter<ReplayTargets>>> lidar;
  std::unique_ptr<ReplaySource<drivers::lowlevel::Parser, LowLevelRouter<ReplayTargets>>> lowlevel;
};

// Opens <run_dir>/captures/*.cap, each parser configured from its header. Throws naming the
// capture that is missing, of another device, or whose set-up does not load.
std::unique_ptr<ReplayStreams> open_replay_streams(const std::filesystem::path& run_dir);

}  // namespace fsae::car
