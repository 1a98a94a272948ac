#include "car/app/loop_only_job.hpp"

#include <cmath>
#include <stdexcept>

namespace fsae::car {
namespace {

const char* result_name(rt::StepResult r) {
  switch (r) {
    case rt::StepResult::ok:
      return "ok";
    case rt::StepResult::skipped:
      return "skipped";
    case rt::StepResult::failed:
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

void check_loop_stack(const rt::LoopParams& loop) {
  // RtThread needs 64 KiB of headroom above the prefault; say it in config terms here.
  if (loop.prefault_stack_kib + 64 > loop.stack_kib) {
    throw std::invalid_argument(
        "loop.prefault_stack_kib (" + std::to_string(loop.prefault_stack_kib) +
        ") must be at least 64 below loop.stack_kib (" + std::to_string(loop.stack_kib) + ")");
  }
}

LoopOnlyJob::LoopOnlyJob(const rt::LoopParams& loop, const LoopOnlyParams& job)
    : loop_(loop),
      job_(job),
      accounting_(rt::period_ns(loop), static_cast<std::uint32_t>(loop.histogram_bound_us)) {
  check_loop_stack(loop);
}

LoopOnlyResult LoopOnlyJob::run_blocking(rt::RtLog& log, const std::atomic<bool>& stop_requested,
                                         ControlHeartbeatWriter* heartbeat) {
  const auto max_cycles = static_cast<std::int64_t>(std::llround(job_.duration_s * loop_.rate_hz));
  const auto load_ns = static_cast<std::int64_t>(std::llround(job_.synthetic_load_us * 1000.0));
  return run_rt_loop_blocking(loop_, accounting_, max_cycles, stop_requested, log,
                              [&](const rt::CycleContext& cycle) {
                                spin_for(cycle.wake_ns, load_ns);
                                if (heartbeat != nullptr) {
                                  const std::int64_t now_ns = rt::monotonic_now_ns();
                                  heartbeat->beat_rt(now_ns, now_ns - cycle.wake_ns);
                                }
                              });
}

nlohmann::ordered_json to_report_json(const LoopResult& r) {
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
