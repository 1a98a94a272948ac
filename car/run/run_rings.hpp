#pragma once
// The rings that carry a run's records to its one writer thread (run_writer.hpp). Producers
// never block: a full ring drops the record and counts it (SpscRing::drops, CaptureRingTee).
//   captures  one ring of fixed chunks per device, filled by its reader (CaptureRingTee);
//   events    one per device (ring drops, from its reader) and one from the loop (operator
//             commands consumed, map offers taken);
//   cycles    the loop's CycleRecord, one per cycle.

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <span>

#include "drivers/capture/capture_format.hpp"
#include "ipc/spsc_ring.hpp"
#include "msg/cycle_record.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::car {

// A capture record travels as one or more chunks; the first says the record's whole length.
// 4 KiB slots: one read of a serial device (DeviceReader's buffer) fits one chunk.
struct CaptureChunk {
  static constexpr std::size_t kBytes = 4096 - 24;
  std::int64_t rx_time_ns = 0;
  std::uint32_t record_bytes = 0;  // the whole record's length (first chunk only)
  std::uint32_t chunk_bytes = 0;
  std::uint8_t first = 0;
  std::array<std::uint8_t, kBytes> bytes;
};

// Capacities: a 10 Hz writer wake-up must never find them full in normal running. The lidar's
// scans are the big records (a Lux scan of ~900 points is ~10 kB, at up to 50 Hz): 2 MiB of
// chunks is ~4 s of them. The serial devices' reads are small and many: 256 chunks each.
using LidarCaptureRing = ipc::SpscRing<CaptureChunk, 512>;
using SerialCaptureRing = ipc::SpscRing<CaptureChunk, 256>;
using DeviceEventRing = ipc::SpscRing<msg::RunEvent, 64>;

// Pushes a record as chunks, all or none (the consumer only ever frees room, so the room seen
// first is there for every chunk). Reader thread side.
template <class Ring>
class CaptureRingTee final : public drivers::CaptureTee {
 public:
  explicit CaptureRingTee(Ring& ring) noexcept : ring_(ring) {}
  bool append(std::int64_t rx_time_ns, std::span<const std::uint8_t> bytes) override {
    const std::size_t chunks =
        std::max<std::size_t>(1, (bytes.size() + CaptureChunk::kBytes - 1) / CaptureChunk::kBytes);
    if (Ring::capacity() - ring_.size_approx() < chunks) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    std::size_t at = 0;
    for (std::size_t k = 0; k < chunks; ++k) {
      const std::size_t n = std::min(CaptureChunk::kBytes, bytes.size() - at);
      (void)ring_.try_push_with([&](CaptureChunk& c) noexcept {
        c.rx_time_ns = rx_time_ns;
        c.record_bytes = static_cast<std::uint32_t>(bytes.size());
        c.chunk_bytes = static_cast<std::uint32_t>(n);
        c.first = k == 0 ? 1 : 0;
        if (n > 0) std::memcpy(c.bytes.data(), bytes.data() + at, n);
      });
      at += n;
    }
    return true;
  }
  // Records refused because the ring had no room for them (any thread).
  [[nodiscard]] std::uint64_t dropped() const noexcept {
    return dropped_.load(std::memory_order_relaxed);
  }

 private:
  Ring& ring_;
  std::atomic<std::uint64_t> dropped_{0};
};

struct RunRings {
  LidarCaptureRing lidar_capture;
  SerialCaptureRing gps_capture, imu_capture, lowlevel_capture;
  CaptureRingTee<SerialCaptureRing> gps_tee{gps_capture}, imu_tee{imu_capture},
      lowlevel_tee{lowlevel_capture};
  CaptureRingTee<LidarCaptureRing> lidar_tee{lidar_capture};
  std::array<DeviceEventRing, msg::kDeviceCount> device_events;  // msg::Device order
  ipc::SpscRing<msg::RunEvent, 512> loop_events;
  ipc::SpscRing<msg::CycleRecord, 1024> cycles;  // ~10 s at 100 Hz

  [[nodiscard]] drivers::CaptureTee& tee(msg::Device d) noexcept {
    switch (d) {
      case msg::Device::gps:
        return gps_tee;
      case msg::Device::imu:
        return imu_tee;
      case msg::Device::lidar:
        return lidar_tee;
      case msg::Device::lowlevel:
        break;
    }
    return lowlevel_tee;
  }
};

}  // namespace fsae::car
