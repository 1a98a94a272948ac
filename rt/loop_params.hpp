#pragma once
// The [loop] parameters: rate and real-time set-up of the fixed-rate loop thread.

#include <cmath>
#include <cstdint>

#include "config/params.hpp"
#include "rt/thread_setup.hpp"

namespace fsae::rt {

struct LoopParams {
  double rate_hz;
  int fifo_priority;
  int cpu;
  bool lock_memory;
  bool hold_cpu_dma_latency;
  bool require_rt;
  int64_t stack_kib;
  int64_t prefault_stack_kib;
  int64_t prefault_heap_kib;
  double warmup_s;
  int64_t histogram_bound_us;
};

// Declared once; the defaults come from here.
const config::Section<LoopParams>& loop_section();

// The thread set-up these parameters ask for.
RtThreadConfig to_thread_config(const LoopParams& params);

[[nodiscard]] inline std::int64_t period_ns(const LoopParams& params) {
  return static_cast<std::int64_t>(std::llround(1e9 / params.rate_hz));
}

}  // namespace fsae::rt
