#include "car/app/loop_only_job.hpp"

#include <cmath>
#include <stdexcept>

#include "rt/alloc_guard.hpp"
#include "rt/rt_thread.hpp"

namespace fsae::car {
namespace {

const char* result_name(rt::StepResult r) {
  switch (r) {
    case rt::StepResult::kOk:
      return "ok";
    case rt::StepResult::kSkipped:
      return "skipped";
    case rt::StepResult::kFailed:
      return "failed";
  }
  return "unknown";
}

// Stands in for fusion and control: burns CPU until `load_ns` after the wake-up.
void spin_for(std::int64_t wake_ns, std::int64_t load_ns) noexcept {
  if (load_ns <= 0) return;
  while (rt::monotonic_now_ns() - wake_ns < load_ns) {
  }
}

}  // namespace

LoopOnlyJob::LoopOnlyJob(const rt::LoopParams& loop, const LoopOnlyParams& job)
    : loop_(loop),
      job_(job),
      accounting_(rt::period_ns(loop), static_cast<std::uint32_t>(loop.histogram_bound_us)) {
  // RtThread needs 64 KiB of headroom above the prefault; say it in config terms here.
  if (loop.prefault_stack_kib + 64 > loop.stack_kib) {
    throw std::invalid_argument(
        "loop.prefault_stack_kib (" + std::to_string(loop.prefault_stack_kib) +
        ") must be at least 64 below loop.stack_kib (" + std::to_string(loop.stack_kib) + ")");
  }
}

LoopOnlyResult LoopOnlyJob::run_blocking(rt::RtLog& log, const std::atomic<bool>& stop_requested,
                                         ControlHeartbeatWriter* heartbeat) {
  LoopOnlyResult result;
  result.rate_hz = loop_.rate_hz;
  const rt::RtThreadConfig thread_config = rt::to_thread_config(loop_);

  result.setup = rt::setup_process_memory(thread_config);
  rt::CpuDmaLatencyHold dma_latency;
  if (thread_config.hold_cpu_dma_latency) {
    result.setup.steps.push_back(dma_latency.acquire(0));
  }

  const std::int64_t period = accounting_.period_ns();
  const auto max_cycles = static_cast<std::int64_t>(std::llround(job_.duration_s * loop_.rate_hz));
  const auto warmup_cycles =
      static_cast<std::int64_t>(std::llround(loop_.warmup_s * loop_.rate_hz));
  const auto load_ns = static_cast<std::int64_t>(std::llround(job_.synthetic_load_us * 1000.0));
  const auto stack_bytes = static_cast<std::size_t>(loop_.stack_kib) * 1024U;
  const bool process_ok = result.setup.all_ok();
  bool refused = false;

  accounting_.reset();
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
    auto work = [&](const rt::CycleContext& cycle) {
      if (!warm && cycle.cycle >= warmup_cycles) {
        heap_at_warmup = rt::thread_heap_calls();
        faults_at_warmup = rt::thread_page_faults();
        warm = true;
      }
      spin_for(cycle.wake_ns, load_ns);
      if (heartbeat != nullptr) {
        const std::int64_t now_ns = rt::monotonic_now_ns();
        heartbeat->beat_rt(now_ns, now_ns - cycle.wake_ns);
      }
      const std::int64_t misses = accounting_.counters().deadline_misses;
      if (misses != logged_misses) {
        (void)log.try_log(rt::LogLevel::kWarn, "deadline miss #{}: cycle {} overran its period",
                          misses, cycle.cycle - 1);
        logged_misses = misses;
      }
    };
    rt::run_periodic_blocking(accounting_, rt::monotonic_now_ns() + period, max_cycles,
                              stop_requested, work);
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
  result.wake_latency = accounting_.wake_latency().summary();
  result.compute = accounting_.compute_time().summary();
  result.counters = accounting_.counters();
  result.heap_counting_active = rt::alloc_counting_active();
  return result;
}

nlohmann::ordered_json to_report_json(const LoopOnlyResult& r) {
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const auto& s : r.setup.steps) {
    steps.push_back({{"step", s.step}, {"result", result_name(s.result)}, {"detail", s.detail}});
  }
  const auto after_warmup = [&](std::int64_t v) -> nlohmann::ordered_json {
    if (!r.warmup_completed) return nullptr;
    return v;
  };
  return {
      {"rate_hz", r.rate_hz},
      {"cycles", r.counters.cycles},
      {"wake_latency_us",
       {{"min", r.wake_latency.min_us},
        {"mean", r.wake_latency.mean_us},
        {"p50", r.wake_latency.p50_us},
        {"p99", r.wake_latency.p99_us},
        {"p999", r.wake_latency.p999_us},
        {"p9999", r.wake_latency.p9999_us},
        {"max", r.wake_latency.max_us},
        {"overflows", r.wake_latency.overflows}}},
      {"compute_us",
       {{"p50", r.compute.p50_us}, {"p99", r.compute.p99_us}, {"max", r.compute.max_us}}},
      {"deadline_misses", r.counters.deadline_misses},
      {"overruns", r.counters.overruns},
      {"heap_calls_after_warmup", after_warmup(r.heap_calls_after_warmup)},
      {"page_faults_after_warmup", after_warmup(r.page_faults_after_warmup)},
      {"heap_counting_active", r.heap_counting_active},
      {"kernel_preempt", rt::kernel_preempt_model()},
      {"rt_setup", steps},
  };
}

}  // namespace fsae::car
