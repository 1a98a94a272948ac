#pragma once
// Start-up steps that make a thread fit for real-time work: memory locking, malloc tuning,
// stack prefault, CPU affinity, SCHED_FIFO priority and the PM-QoS CPU latency request.
// Each step reports its own status so a caller can run degraded on a machine without RT
// permission (a laptop) and still say exactly what is missing. These calls may block and
// allocate: call them before the loop starts, never from it.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fsae::rt {

struct RtThreadConfig {
  int fifo_priority = 80;   // SCHED_FIFO priority 1..99; 0 keeps SCHED_OTHER
  int cpu = -1;             // pin to this CPU; -1 leaves affinity alone
  bool lock_memory = true;  // mlockall(MCL_CURRENT | MCL_FUTURE) + malloc tuning
  std::size_t prefault_stack_bytes = 256 * 1024;
  std::size_t prefault_heap_bytes = 8 * 1024 * 1024;
  bool hold_cpu_dma_latency = true;  // open /dev/cpu_dma_latency, write 0, keep it open
  bool require_rt = false;           // a failed step is an error instead of a warning
};

enum class StepResult { ok, skipped, failed };

struct StepStatus {
  std::string step;  // e.g. "sched_fifo"
  StepResult result = StepResult::skipped;
  std::string detail;  // what was done, or the errno text of the failure
};

struct RtSetupReport {
  std::vector<StepStatus> steps;
  [[nodiscard]] bool all_ok() const;
  [[nodiscard]] std::string failures() const;  // "sched_fifo: Operation not permitted; ..."
};

// Holds a PM-QoS request on /dev/cpu_dma_latency for as long as the object lives: the kernel
// drops the request when the fd closes (Documentation/power/pm_qos_interface.rst).
class CpuDmaLatencyHold {
 public:
  CpuDmaLatencyHold() = default;
  CpuDmaLatencyHold(const CpuDmaLatencyHold&) = delete;
  CpuDmaLatencyHold& operator=(const CpuDmaLatencyHold&) = delete;
  CpuDmaLatencyHold(CpuDmaLatencyHold&& other) noexcept;
  CpuDmaLatencyHold& operator=(CpuDmaLatencyHold&& other) noexcept;
  ~CpuDmaLatencyHold();

  // Returns the status of the attempt; on success the request is held.
  StepStatus acquire(int latency_us);
  [[nodiscard]] bool held() const noexcept { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Process-wide steps: mlockall and malloc tuning (no trimming, no mmap'd chunks, so freed
// memory stays resident and locked), and a heap prefault. Run once, before creating RT threads.
RtSetupReport setup_process_memory(const RtThreadConfig& config);

// Steps for the calling thread: affinity, SCHED_FIFO and stack prefault.
RtSetupReport setup_current_thread(const RtThreadConfig& config);

// Keeps the calling thread (and the threads it creates later, which inherit its mask) off
// `cpu`, so housekeeping threads (logger, main) never share the RT loop's CPU. Skipped when
// cpu < 0 or this is the only CPU allowed.
StepStatus keep_off_cpu(int cpu);

// Touches `bytes` of the calling thread's stack so later use takes no page fault.
void prefault_stack(std::size_t bytes) noexcept;

// A config-independent check: is this a PREEMPT_RT kernel? (/sys/kernel/realtime reads 1.)
[[nodiscard]] bool kernel_is_preempt_rt();

// "PREEMPT_DYNAMIC", "PREEMPT_RT", ... from uname -v, for reports.
[[nodiscard]] std::string kernel_preempt_model();

}  // namespace fsae::rt
