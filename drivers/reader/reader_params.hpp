#pragma once
// The [drivers.readers] parameters: the real-time set-up of the device threads. Every reader and
// the low-level writer run SCHED_FIFO below the loop (design.md §3), so a sensor flooding its
// link can delay its own thread but never the loop.

#include <cstdint>
#include <string>

#include "config/params.hpp"
#include "rt/loop_params.hpp"
#include "rt/thread_setup.hpp"

namespace fsae::drivers {

struct ReaderParams {
  int gps_priority;
  int imu_priority;
  int lidar_priority;
  int lowlevel_priority;  // the low-level reader and writer
  int cpu;
  int read_timeout_ms;
  int64_t stack_kib;
};

const config::Section<ReaderParams>& reader_section();

enum class ReaderDevice : std::uint8_t { gps, imu, lidar, lowlevel };
[[nodiscard]] const char* to_string(ReaderDevice device) noexcept;

// Throws std::invalid_argument naming both keys when a reader would not run below the loop.
void check_below_loop(const ReaderParams& readers, const rt::LoopParams& loop);

// The thread set-up for one device's thread: priority, CPU and half its stack prefaulted.
// Memory locking and the DMA-latency request are process-wide, made once by the loop's set-up.
[[nodiscard]] rt::RtThreadConfig reader_thread_config(const ReaderParams& params,
                                                      ReaderDevice device, bool require_rt);

}  // namespace fsae::drivers
