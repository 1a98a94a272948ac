#pragma once
// `fsae-control --loop-only`: the real loop machinery (RT thread, absolute-time releases,
// statistics, RT logging) with no sensors, for measuring wake-up jitter and deadline misses.
// Given the watchdog's segment, the loop also writes the control heartbeat every cycle, so the
// watchdog supervises the real process (killed, stopped, or its loop no longer cycling).

#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "car/app/heartbeat_writer.hpp"
#include "car/app/loop_only_params.hpp"
#include "car/app/rt_loop.hpp"
#include "rt/latency_histogram.hpp"
#include "rt/loop_params.hpp"
#include "rt/periodic_loop.hpp"
#include "rt/rt_log.hpp"
#include "rt/thread_setup.hpp"

namespace fsae::car {

using LoopOnlyResult = LoopResult;

class LoopOnlyJob {
 public:
  LoopOnlyJob(const rt::LoopParams& loop, const LoopOnlyParams& job);

  // Runs the loop on its own RT thread until the duration passes or stop_requested is set.
  // Blocks. Throws std::runtime_error when require_rt is set and a set-up step failed.
  // `heartbeat`, when given, beats once per cycle after the cycle's work.
  LoopOnlyResult run_blocking(rt::RtLog& log, const std::atomic<bool>& stop_requested,
                              ControlHeartbeatWriter* heartbeat = nullptr);

  // The pooled wake-up latency histogram of the last run (for --histogram-file).
  [[nodiscard]] const rt::LatencyHistogram& wake_latency() const {
    return accounting_.wake_latency();
  }

 private:
  rt::LoopParams loop_;
  LoopOnlyParams job_;
  rt::LoopAccounting accounting_;
};

// The report of the schema: rate, cycles, wake latency and compute percentiles in µs,
// deadline misses, overruns, heap calls and page faults after warm-up; plus the set-up steps.
nlohmann::ordered_json to_report_json(const LoopResult& result);

}  // namespace fsae::car
