#include "rt/thread_setup.hpp"

#include <fcntl.h>
#include <malloc.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <memory>

namespace fsae::rt {
namespace {

StepStatus ok(std::string step, std::string detail) {
  return {std::move(step), StepResult::ok, std::move(detail)};
}
StepStatus failed(std::string step, std::string what, int err) {
  return {std::move(step), StepResult::failed, what + ": " + std::strerror(err)};
}
StepStatus skipped(std::string step, std::string why) {
  return {std::move(step), StepResult::skipped, std::move(why)};
}

StepStatus lock_memory() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // The sanitizers reserve terabytes of shadow memory; locking it all would fail or thrash.
  return skipped("mlockall", "sanitizer build: shadow memory cannot be locked");
#endif
  // With MCL_FUTURE every later mapping is locked too, including new thread stacks.
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    return failed("mlockall", "mlockall(MCL_CURRENT|MCL_FUTURE)", errno);
  }
  return ok("mlockall", "current and future pages locked");
}

StepStatus tune_malloc() {
  // Freed memory must stay in the (locked) heap: a trim or an munmap would make the next
  // allocation fault (LinuxCNC configure_memory(), research/realtime.md §3.5).
  const bool trim = mallopt(M_TRIM_THRESHOLD, -1) == 1;
  const bool mmap_off = mallopt(M_MMAP_MAX, 0) == 1;
  // One arena: per-thread arenas reserve 64 MiB each, which MCL_FUTURE would lock.
  const bool arenas = mallopt(M_ARENA_MAX, 1) == 1;
  if (!(trim && mmap_off && arenas)) {
    return {"malloc_tuning", StepResult::failed, "mallopt refused a setting"};
  }
  return ok("malloc_tuning", "no trim, no mmap chunks, one arena");
}

StepStatus prefault_heap(std::size_t bytes) {
  if (bytes == 0) return skipped("prefault_heap", "0 bytes configured");
  // Touch and free a block: with trimming off the pages stay mapped (and locked) for reuse.
  std::unique_ptr<unsigned char[]> block(new (std::nothrow) unsigned char[bytes]);
  if (!block) return {"prefault_heap", StepResult::failed, "allocation failed"};
  const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  volatile unsigned char* p = block.get();
  for (std::size_t i = 0; i < bytes; i += page) p[i] = 1;
  return ok("prefault_heap", std::to_string(bytes / 1024) + " KiB touched");
}

StepStatus set_affinity(int cpu) {
  if (cpu < 0) return skipped("cpu_affinity", "no CPU configured");
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<unsigned>(cpu), &set);
  if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set); rc != 0) {
    return failed("cpu_affinity", "pin to CPU " + std::to_string(cpu), rc);
  }
  return ok("cpu_affinity", "pinned to CPU " + std::to_string(cpu));
}

StepStatus set_fifo(int priority) {
  if (priority <= 0) return skipped("sched_fifo", "priority 0: SCHED_OTHER kept");
  sched_param param{};
  param.sched_priority = priority;
  if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); rc != 0) {
    return failed("sched_fifo", "SCHED_FIFO priority " + std::to_string(priority), rc);
  }
  return ok("sched_fifo", "SCHED_FIFO priority " + std::to_string(priority));
}

}  // namespace

bool RtSetupReport::all_ok() const {
  for (const auto& s : steps) {
    if (s.result == StepResult::failed) return false;
  }
  return true;
}

std::string RtSetupReport::failures() const {
  std::string out;
  for (const auto& s : steps) {
    if (s.result != StepResult::failed) continue;
    if (!out.empty()) out += "; ";
    out += s.step + ": " + s.detail;
  }
  return out;
}

CpuDmaLatencyHold::CpuDmaLatencyHold(CpuDmaLatencyHold&& other) noexcept : fd_(other.fd_) {
  other.fd_ = -1;
}

CpuDmaLatencyHold& CpuDmaLatencyHold::operator=(CpuDmaLatencyHold&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

CpuDmaLatencyHold::~CpuDmaLatencyHold() {
  if (fd_ >= 0) close(fd_);
}

StepStatus CpuDmaLatencyHold::acquire(int latency_us) {
  const int fd = open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
  if (fd < 0) return failed("cpu_dma_latency", "open /dev/cpu_dma_latency", errno);
  // The device takes a binary s32 in µs.
  const auto value = static_cast<std::int32_t>(latency_us);
  if (write(fd, &value, sizeof(value)) != static_cast<ssize_t>(sizeof(value))) {
    const int err = errno;
    close(fd);
    return failed("cpu_dma_latency", "write /dev/cpu_dma_latency", err);
  }
  if (fd_ >= 0) close(fd_);
  fd_ = fd;
  return ok("cpu_dma_latency", "held at " + std::to_string(latency_us) + " us");
}

RtSetupReport setup_process_memory(const RtThreadConfig& config) {
  RtSetupReport report;
  if (!config.lock_memory) {
    report.steps.push_back(skipped("mlockall", "memory locking disabled in config"));
    return report;
  }
  report.steps.push_back(tune_malloc());
  report.steps.push_back(lock_memory());
  report.steps.push_back(prefault_heap(config.prefault_heap_bytes));
  return report;
}

RtSetupReport setup_current_thread(const RtThreadConfig& config) {
  RtSetupReport report;
  report.steps.push_back(set_affinity(config.cpu));
  report.steps.push_back(set_fifo(config.fifo_priority));
  prefault_stack(config.prefault_stack_bytes);
  report.steps.push_back(
      ok("prefault_stack", std::to_string(config.prefault_stack_bytes / 1024) + " KiB touched"));
  return report;
}

StepStatus keep_off_cpu(int cpu) {
  if (cpu < 0) return skipped("housekeeping_affinity", "no RT CPU configured");
  cpu_set_t set;
  CPU_ZERO(&set);
  if (const int rc = pthread_getaffinity_np(pthread_self(), sizeof(set), &set); rc != 0) {
    return failed("housekeeping_affinity", "read affinity", rc);
  }
  CPU_CLR(static_cast<unsigned>(cpu), &set);
  if (CPU_COUNT(&set) == 0) {
    return skipped("housekeeping_affinity",
                   "CPU " + std::to_string(cpu) + " is the only one allowed");
  }
  if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof(set), &set); rc != 0) {
    return failed("housekeeping_affinity", "keep off CPU " + std::to_string(cpu), rc);
  }
  return ok("housekeeping_affinity", "main and logger threads kept off CPU " + std::to_string(cpu));
}

// noinline and a volatile buffer keep the compiler from shrinking or eliding the touch.
[[gnu::noinline]] void prefault_stack(std::size_t bytes) noexcept {
  constexpr std::size_t kChunk = 16 * 1024;
  volatile unsigned char buffer[kChunk];
  for (std::size_t i = 0; i < kChunk; i += 256) buffer[i] = 0;
  asm volatile("" : : "r"(buffer) : "memory");  // the writes must happen
  if (bytes > kChunk) prefault_stack(bytes - kChunk);
}

bool kernel_is_preempt_rt() {
  std::ifstream f("/sys/kernel/realtime");
  int v = 0;
  return static_cast<bool>(f >> v) && v == 1;
}

std::string kernel_preempt_model() {
  utsname u{};
  if (uname(&u) != 0) return "unknown";
  const std::string version = u.version;
  for (const char* model : {"PREEMPT_RT", "PREEMPT_DYNAMIC", "PREEMPT"}) {
    if (version.find(model) != std::string::npos) return model;
  }
  return "none";
}

}  // namespace fsae::rt
