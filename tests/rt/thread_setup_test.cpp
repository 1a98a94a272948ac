#include "rt/thread_setup.hpp"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <thread>

#include "rt/rt_thread.hpp"

namespace fsae::rt {
namespace {

const StepStatus* find_step(const RtSetupReport& r, const std::string& name) {
  for (const auto& s : r.steps) {
    if (s.step == name) return &s;
  }
  return nullptr;
}

TEST(ThreadSetup, PriorityZeroAndNoCpuAreSkipped) {
  RtThreadConfig c;
  c.fifo_priority = 0;
  c.cpu = -1;
  c.prefault_stack_bytes = 32 * 1024;
  RtSetupReport report;
  RtThread t("setup-skip", c, 256 * 1024, [&](const RtSetupReport& r) { report = r; });
  t.join();
  ASSERT_NE(find_step(report, "sched_fifo"), nullptr);
  EXPECT_EQ(find_step(report, "sched_fifo")->result, StepResult::skipped);
  EXPECT_EQ(find_step(report, "cpu_affinity")->result, StepResult::skipped);
  EXPECT_TRUE(report.all_ok());
}

TEST(ThreadSetup, FifoStepReportsWhatTheKernelDid) {
  RtThreadConfig c;
  c.fifo_priority = 10;
  c.cpu = 0;
  RtSetupReport report;
  int policy = -1;
  int priority = -1;
  cpu_set_t affinity;
  CPU_ZERO(&affinity);
  RtThread t("setup-fifo", c, 512 * 1024, [&](const RtSetupReport& r) {
    report = r;
    sched_param p{};
    pthread_getschedparam(pthread_self(), &policy, &p);
    priority = p.sched_priority;
    pthread_getaffinity_np(pthread_self(), sizeof(affinity), &affinity);
  });
  t.join();
  const StepStatus* fifo = find_step(report, "sched_fifo");
  ASSERT_NE(fifo, nullptr);
  if (fifo->result == StepResult::ok) {
    EXPECT_EQ(policy, SCHED_FIFO);
    EXPECT_EQ(priority, 10);
  } else {
    EXPECT_EQ(fifo->result, StepResult::failed);
    EXPECT_NE(policy, SCHED_FIFO);
    EXPECT_FALSE(fifo->detail.empty());
    EXPECT_FALSE(report.all_ok());
    EXPECT_NE(report.failures().find("sched_fifo"), std::string::npos);
  }
  EXPECT_EQ(find_step(report, "cpu_affinity")->result, StepResult::ok);
  EXPECT_TRUE(CPU_ISSET(0, &affinity));
  EXPECT_EQ(CPU_COUNT(&affinity), 1);
}

TEST(ThreadSetup, AffinityToAMissingCpuFailsWithReason) {
  RtThreadConfig c;
  c.fifo_priority = 0;
  c.cpu = 1000;
  RtSetupReport report;
  RtThread t("setup-badcpu", c, 512 * 1024, [&](const RtSetupReport& r) { report = r; });
  t.join();
  const StepStatus* s = find_step(report, "cpu_affinity");
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->result, StepResult::failed);
  EXPECT_NE(s->detail.find("CPU 1000"), std::string::npos) << s->detail;
}

TEST(ThreadSetup, CpuDmaLatencyHoldReportsOutcome) {
  CpuDmaLatencyHold hold;
  const StepStatus s = hold.acquire(0);
  EXPECT_EQ(s.result == StepResult::ok, hold.held());
  if (!hold.held()) {
    EXPECT_NE(s.detail.find("/dev/cpu_dma_latency"), std::string::npos);
  }
}

TEST(ThreadSetup, StackTooSmallForThePrefaultIsRefused) {
  RtThreadConfig c;
  c.fifo_priority = 0;
  c.prefault_stack_bytes = 256 * 1024;
  bool ran = false;
  EXPECT_THROW(RtThread("setup-small", c, 256 * 1024, [&](const RtSetupReport&) { ran = true; }),
               std::invalid_argument);
  EXPECT_FALSE(ran);
}

TEST(ThreadSetup, KeepOffCpuClearsOnlyThatCpu) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "needs two CPUs";
  StepStatus s;
  cpu_set_t after;
  CPU_ZERO(&after);
  std::thread t([&] {
    s = keep_off_cpu(0);
    pthread_getaffinity_np(pthread_self(), sizeof(after), &after);
  });
  t.join();
  EXPECT_EQ(s.result, StepResult::ok) << s.detail;
  EXPECT_FALSE(CPU_ISSET(0, &after));
  EXPECT_TRUE(CPU_ISSET(1, &after));
  EXPECT_EQ(keep_off_cpu(-1).result, StepResult::skipped);
}

TEST(ThreadSetup, KernelModelIsNamed) {
  EXPECT_FALSE(kernel_preempt_model().empty());
}

}  // namespace
}  // namespace fsae::rt
