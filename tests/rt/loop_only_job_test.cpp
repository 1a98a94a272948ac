#include "car/app/loop_only_job.hpp"

#include <gtest/gtest.h>

#include "tests/rt/build_flavour.hpp"

namespace fsae::car {
namespace {

rt::LoopParams fast_params() {
  rt::LoopParams p = rt::loop_section().defaults();
  p.rate_hz = 1000.0;
  p.warmup_s = 0.1;
  p.fifo_priority = 0;  // tests run beside other tests: no RT priority needed here
  p.prefault_heap_kib = 1024;
  p.hold_cpu_dma_latency = false;
  p.lock_memory = false;  // mlockall(MCL_FUTURE) would outlive the test in this process
  return p;
}

TEST(LoopOnlyJob, ReportHasTheIssueSchemaAndZeroHeapAndFaults) {
  LoopOnlyParams job = loop_only_section().defaults();
  job.duration_s = 0.4;
  LoopOnlyJob loop(fast_params(), job);
  rt::RtLog log;
  std::atomic<bool> stop{false};
  const LoopOnlyResult r = loop.run_blocking(log, stop);
  EXPECT_EQ(r.counters.cycles, 400);
  EXPECT_TRUE(r.warmup_completed);
  EXPECT_TRUE(r.heap_counting_active);
  EXPECT_EQ(r.heap_calls_after_warmup, 0);
  if (test::kPageFaultsMeaningful) {
    EXPECT_EQ(r.page_faults_after_warmup, 0);
  }

  const nlohmann::ordered_json j = to_report_json(r);
  for (const char* key : {"rate_hz", "cycles", "wake_latency_us", "compute_us", "deadline_misses",
                          "overruns", "heap_calls_after_warmup", "page_faults_after_warmup"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"min", "p50", "p99", "p999", "max"}) {
    EXPECT_TRUE(j["wake_latency_us"].contains(key)) << key;
  }
  for (const char* key : {"p50", "p99", "max"}) EXPECT_TRUE(j["compute_us"].contains(key)) << key;
  EXPECT_EQ(j["cycles"], 400);
  EXPECT_LE(j["wake_latency_us"]["min"].get<double>(), j["wake_latency_us"]["p50"].get<double>());
  EXPECT_LE(j["wake_latency_us"]["p99"].get<double>(), j["wake_latency_us"]["max"].get<double>());
}

TEST(LoopOnlyJob, SyntheticLoadShowsInComputeTime) {
  LoopOnlyParams job = loop_only_section().defaults();
  job.duration_s = 0.2;
  job.synthetic_load_us = 300.0;
  LoopOnlyJob loop(fast_params(), job);
  rt::RtLog log;
  std::atomic<bool> stop{false};
  const LoopOnlyResult r = loop.run_blocking(log, stop);
  EXPECT_GE(r.compute.p50_us, 299.0);
}

TEST(LoopOnlyJob, RunShorterThanWarmupReportsNoCounts) {
  LoopOnlyParams job = loop_only_section().defaults();
  job.duration_s = 0.05;  // less than the 0.1 s warm-up
  LoopOnlyJob loop(fast_params(), job);
  rt::RtLog log;
  std::atomic<bool> stop{false};
  const LoopOnlyResult r = loop.run_blocking(log, stop);
  EXPECT_FALSE(r.warmup_completed);
  EXPECT_TRUE(to_report_json(r)["heap_calls_after_warmup"].is_null());
}

TEST(LoopOnlyJob, RequireRtTurnsAFailedStepIntoAnError) {
  rt::LoopParams p = fast_params();
  p.cpu = 1000;  // no such CPU: the affinity step fails
  p.require_rt = true;
  LoopOnlyParams job = loop_only_section().defaults();
  job.duration_s = 0.05;
  LoopOnlyJob loop(p, job);
  rt::RtLog log;
  std::atomic<bool> stop{false};
  try {
    (void)loop.run_blocking(log, stop);
    FAIL() << "expected require_rt to refuse";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cpu_affinity"), std::string::npos) << e.what();
  }
}

TEST(LoopOnlyJob, PrefaultLargerThanStackIsRejected) {
  rt::LoopParams p = fast_params();
  p.stack_kib = 128;
  p.prefault_stack_kib = 256;
  EXPECT_THROW(LoopOnlyJob(p, loop_only_section().defaults()), std::invalid_argument);
}

}  // namespace
}  // namespace fsae::car
