#pragma once
// fsae-control's device side: one ReaderThread per device (GPS, IMU, lidar, low-level board),
// each at its priority below the loop ([drivers.readers]), filling the SpscRings the loop
// drains, and the low-level writer thread the loop feeds. Start-up (I/O, may block):
// open_or_refuse_blocking() opens every link once and names a missing device; start_blocking()
// runs each device's start-up on its thread (MTK rate and sentences, the Xsens configuration,
// the IBEO's scan frequency and StartMeasure) and names the first that fails. While running,
// a lost link is reopened by its StreamLink with back-off and the start-up is run again.
// link_health_rt() and the rings are the loop's side (wait-free).

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "car/app/device_endpoints.hpp"
#include "car/run/run_rings.hpp"
#include "drivers/ibeo/ibeo_messages.hpp"
#include "drivers/ibeo/ibeo_params.hpp"
#include "drivers/lowlevel/lowlevel_messages.hpp"
#include "drivers/lowlevel/lowlevel_params.hpp"
#include "drivers/nmea/gps_epoch.hpp"
#include "drivers/nmea/nmea_params.hpp"
#include "drivers/reader/device_reader.hpp"
#include "drivers/reader/link_params.hpp"
#include "drivers/reader/lowlevel_writer.hpp"
#include "drivers/reader/reader_params.hpp"
#include "drivers/reader/wake_signal.hpp"
#include "drivers/xsens/xsens_messages.hpp"
#include "drivers/xsens/xsens_params.hpp"
#include "ipc/spsc_ring.hpp"
#include "msg/actuator_command.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::car {

// Ring sizes: at least 0.3 s of each stream at its rate, so a loop that misses a few cycles
// loses nothing (GPS 10 Hz max, IMU 100 Hz, lidar 50 Hz max, low-level status ~20 Hz).
struct DeviceRings {
  ipc::SpscRing<drivers::nmea::GpsEpoch, 8> gps;
  ipc::SpscRing<drivers::xsens::XsensData, 64> imu;
  ipc::SpscRing<drivers::ibeo::IbeoScan, 16> scans;
  ipc::SpscRing<drivers::ibeo::IbeoObjectList, 16> objects;
  ipc::SpscRing<drivers::lowlevel::Status, 16> lowlevel_status;
  ipc::SpscRing<drivers::lowlevel::ErrorReport, 16> lowlevel_errors;
  ipc::SpscRing<msg::ActuatorCommand, 16> commands;  // loop -> low-level writer
};

struct DeviceSettings {
  DeviceEndpoints endpoints;
  drivers::ReaderParams readers;
  drivers::LinkParams links;
  drivers::nmea::NmeaParams nmea;
  drivers::xsens::XsensParams xsens;
  drivers::ibeo::IbeoParams ibeo;
  drivers::lowlevel::LowLevelParams lowlevel;
  double writer_stale_after_s = 0.15;
  double startup_timeout_s = 5.0;
  std::uint64_t latency_from_cycle = 0;  // the loop's warm-up, in cycles
  bool require_rt = false;
};

// Per device, for the exit report.
struct DeviceReport {
  const char* name = "";
  drivers::ReaderStatus status;
  std::uint64_t restarts = 0;  // start-ups run again after a reconnect
};

class DeviceThreads {
 public:
  // Builds links, parsers and rings (allocates; start-up only). Throws std::invalid_argument
  // for settings that cannot work (an IBEO scan frequency, an Xsens rate).
  // run: where the readers tee their reads and report ring drops (the run directory's
  // rings); nullptr records nothing.
  explicit DeviceThreads(const DeviceSettings& settings, RunRings* run = nullptr);
  ~DeviceThreads();
  DeviceThreads(const DeviceThreads&) = delete;
  DeviceThreads& operator=(const DeviceThreads&) = delete;

  // Opens every link once. Returns "" or the first missing device, named first, e.g.
  // "gps: serial /dev/ttyX: open: No such file or directory".
  [[nodiscard]] std::string open_or_refuse_blocking();
  // Starts the threads and waits for every start-up. Returns "" or the first error.
  [[nodiscard]] std::string start_blocking();
  void stop();  // requests every thread to stop and joins them (idempotent)

  [[nodiscard]] DeviceRings& rings() noexcept { return *rings_; }
  [[nodiscard]] drivers::WakeSignal& writer_wake() noexcept { return wake_; }

  // RT: the loop's view of each link (msg::Device order).
  [[nodiscard]] msg::DeviceHealth link_health_rt(msg::Device device) const noexcept;

  // After stop(): counters of every reader, the writer's counters and latencies.
  [[nodiscard]] std::array<DeviceReport, msg::kDeviceCount> reports() const;
  [[nodiscard]] const drivers::LowLevelWriterCounters& writer_counters() const;
  [[nodiscard]] const drivers::WriterLatency& writer_latency() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<DeviceRings> rings_;
  drivers::WakeSignal wake_;
};

}  // namespace fsae::car
