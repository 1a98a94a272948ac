#include "drivers/reader/reader_params.hpp"

#include <stdexcept>

namespace fsae::drivers {

const config::Section<ReaderParams>& reader_section() {
  using P = ReaderParams;
  // The low-level link is the most urgent (actuator feedback and the writer), then the IMU at
  // 100 Hz, the GPS, and the lidar, whose 80 kB scans take longest to parse.
  static const config::Section<P> section{
      "drivers.readers",
      {
          config::integer("gps_priority", &P::gps_priority, "", 0, 97, 60,
                          "SCHED_FIFO priority of the GPS reader (0: SCHED_OTHER)"),
          config::integer("imu_priority", &P::imu_priority, "", 0, 97, 62,
                          "SCHED_FIFO priority of the IMU reader (0: SCHED_OTHER)"),
          config::integer("lidar_priority", &P::lidar_priority, "", 0, 97, 58,
                          "SCHED_FIFO priority of the lidar reader (0: SCHED_OTHER)"),
          config::integer("lowlevel_priority", &P::lowlevel_priority, "", 0, 97, 64,
                          "SCHED_FIFO priority of the low-level reader and writer"),
          config::integer("cpu", &P::cpu, "", -1, 1023, -1,
                          "CPU the device threads are pinned to (-1: any)"),
          config::integer("read_timeout_ms", &P::read_timeout_ms, "ms", 1, 1000, 100,
                          "Longest wait for bytes before a reader publishes its counters"),
          config::integer("stack_kib", &P::stack_kib, "KiB", 128, 16384, 256,
                          "Stack of each device thread"),
      }};
  return section;
}

const char* to_string(ReaderDevice device) noexcept {
  switch (device) {
    case ReaderDevice::gps:
      return "gps";
    case ReaderDevice::imu:
      return "imu";
    case ReaderDevice::lidar:
      return "lidar";
    case ReaderDevice::lowlevel:
      return "lowlevel";
  }
  return "?";
}

namespace {
int priority_of(const ReaderParams& p, ReaderDevice device) {
  switch (device) {
    case ReaderDevice::gps:
      return p.gps_priority;
    case ReaderDevice::imu:
      return p.imu_priority;
    case ReaderDevice::lidar:
      return p.lidar_priority;
    case ReaderDevice::lowlevel:
      return p.lowlevel_priority;
  }
  return 0;
}
}  // namespace

void check_below_loop(const ReaderParams& readers, const rt::LoopParams& loop) {
  if (loop.fifo_priority == 0) return;  // the loop itself runs SCHED_OTHER: nothing to order
  for (const ReaderDevice d :
       {ReaderDevice::gps, ReaderDevice::imu, ReaderDevice::lidar, ReaderDevice::lowlevel}) {
    const int p = priority_of(readers, d);
    if (p >= loop.fifo_priority) {
      throw std::invalid_argument(
          "drivers.readers." + std::string(to_string(d)) + "_priority = " + std::to_string(p) +
          " must be below loop.fifo_priority = " + std::to_string(loop.fifo_priority));
    }
  }
}

rt::RtThreadConfig reader_thread_config(const ReaderParams& params, ReaderDevice device,
                                        bool require_rt) {
  rt::RtThreadConfig c;
  c.fifo_priority = priority_of(params, device);
  c.cpu = params.cpu;
  c.prefault_stack_bytes = static_cast<std::size_t>(params.stack_kib) * 1024 / 2;
  c.require_rt = require_rt;
  return c;
}

}  // namespace fsae::drivers
