#pragma once
// The loop machinery both jobs of fsae-control run: process memory set-up (mlockall, heap
// prefault), /dev/cpu_dma_latency held, an RtThread with its explicit stack, absolute-time
// releases, and heap calls and page faults counted in the loop thread after warm-up. The work
// is the job's (a synthetic load, or the whole control cycle). Blocks for the whole run.

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "rt/alloc_guard.hpp"
#include "rt/latency_histogram.hpp"
#include "rt/loop_params.hpp"
#include "rt/periodic_loop.hpp"
#include "rt/rt_log.hpp"
#include "rt/rt_thread.hpp"
#include "rt/thread_setup.hpp"

namespace fsae::car {

struct LoopResult {
  double rate_hz = 0;
  rt::LatencySummary wake_latency;
  rt::LatencySummary compute;
  rt::LoopCounters counters;
  std::int64_t heap_calls_after_warmup = 0;
  std::int64_t page_faults_after_warmup = 0;
  bool heap_counting_active = false;
  bool warmup_completed = false;  // false when the run ended before warm-up did
  rt::RtSetupReport setup;
};

// Throws std::invalid_argument when the stack would not leave RtThread its 64 KiB headroom.
void check_loop_stack(const rt::LoopParams& loop);

// Runs `work(const rt::CycleContext&)` every period on the RT thread until max_cycles
// (negative: no limit) or stop_requested. Throws std::runtime_error when loop.require_rt is
// set and a set-up step failed.
template <class Work>
LoopResult run_rt_loop_blocking(const rt::LoopParams& loop, rt::LoopAccounting& accounting,
                                std::int64_t max_cycles, const std::atomic<bool>& stop_requested,
                                rt::RtLog& log, Work&& work) {
  LoopResult result;
  result.rate_hz = loop.rate_hz;
  const rt::RtThreadConfig thread_config = rt::to_thread_config(loop);
  result.setup = rt::setup_process_memory(thread_config);
  rt::CpuDmaLatencyHold dma_latency;
  if (thread_config.hold_cpu_dma_latency) result.setup.steps.push_back(dma_latency.acquire(0));

  const auto warmup_cycles = static_cast<std::int64_t>(std::llround(loop.warmup_s * loop.rate_hz));
  const auto stack_bytes = static_cast<std::size_t>(loop.stack_kib) * 1024U;
  const bool process_ok = result.setup.all_ok();
  bool refused = false;
  accounting.reset();
  rt::RtThread thread("fsae-loop", thread_config, stack_bytes, [&](const rt::RtSetupReport& r) {
    result.setup.steps.insert(result.setup.steps.end(), r.steps.begin(), r.steps.end());
    if (thread_config.require_rt && !(process_ok && r.all_ok())) {
      refused = true;
      return;
    }
    rt::HeapCalls heap_at_warmup;
    rt::PageFaults faults_at_warmup;
    bool warm = false;
    std::int64_t logged_misses = 0;
    auto cycle_work = [&](const rt::CycleContext& cycle) {
      if (!warm && cycle.cycle >= warmup_cycles) {
        heap_at_warmup = rt::thread_heap_calls();
        faults_at_warmup = rt::thread_page_faults();
        warm = true;
      }
      work(cycle);
      const std::int64_t misses = accounting.counters().deadline_misses;
      if (misses != logged_misses) {
        (void)log.try_log(rt::LogLevel::warn, "deadline miss #{}: cycle {} overran its period",
                          misses, cycle.cycle - 1);
        logged_misses = misses;
      }
    };
    rt::run_periodic_blocking(accounting, rt::monotonic_now_ns() + accounting.period_ns(),
                              max_cycles, stop_requested, cycle_work);
    if (warm) {
      result.warmup_completed = true;
      result.heap_calls_after_warmup =
          static_cast<std::int64_t>((rt::thread_heap_calls() - heap_at_warmup).total());
      result.page_faults_after_warmup =
          static_cast<std::int64_t>((rt::thread_page_faults() - faults_at_warmup).total());
    }
  });
  thread.join();
  if (refused) {
    throw std::runtime_error("real-time set-up failed and loop.require_rt is set: " +
                             result.setup.failures());
  }
  result.wake_latency = accounting.wake_latency().summary();
  result.compute = accounting.compute_time().summary();
  result.counters = accounting.counters();
  result.heap_counting_active = rt::alloc_counting_active();
  return result;
}

}  // namespace fsae::car
