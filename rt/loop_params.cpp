#include "rt/loop_params.hpp"

namespace fsae::rt {

const config::Section<LoopParams>& loop_section() {
  using P = LoopParams;
  static const config::Section<P> section{
      "loop",
      {
          // 100 Hz for fsae-control's whole job: the Xsens streams at 100 Hz, so each cycle
          // consumes exactly one fresh IMU sample (faster cycles would find none, slower ones
          // would delay each command by up to two); 10 ms leaves the cycle's 1 ms compute target
          // (10 %) room for a lidar scan, and 100 command frames/s (14 B each) fill only 12 % of
          // the board's 115200-baud link. GPS (5-10 Hz) and lidar (12.5-50 Hz) arrive slower.
          config::real("rate_hz", &P::rate_hz, "Hz", 1.0, 10000.0, 100.0,
                       "Release rate of the loop; 100 = one cycle per 100 Hz IMU sample"),
          // 80 leaves room above for the watchdog (design.md §2) and below for reader threads.
          config::integer("fifo_priority", &P::fifo_priority, "", 0, 98, 80,
                          "SCHED_FIFO priority of the loop thread (0 = SCHED_OTHER)"),
          config::integer("cpu", &P::cpu, "", -1, 1023, -1,
                          "CPU to pin the loop thread to (-1 = no pinning)"),
          config::flag("lock_memory", &P::lock_memory, true,
                       "mlockall and keep freed heap resident"),
          config::flag("hold_cpu_dma_latency", &P::hold_cpu_dma_latency, true,
                       "Hold /dev/cpu_dma_latency at 0 us while running"),
          config::flag("require_rt", &P::require_rt, false,
                       "Fail at start-up when any RT set-up step fails (else warn and run)"),
          config::integer("stack_kib", &P::stack_kib, "KiB", 64, 65536, 512,
                          "Stack size of the loop thread"),
          config::integer("prefault_stack_kib", &P::prefault_stack_kib, "KiB", 0, 32768, 256,
                          "Stack touched before the loop starts (at most stack_kib - 64)"),
          config::integer("prefault_heap_kib", &P::prefault_heap_kib, "KiB", 0, 1048576, 8192,
                          "Heap touched and kept resident at start-up"),
          config::real("warmup_s", &P::warmup_s, "s", 0.0, 60.0, 1.0,
                       "Time after start before heap calls and page faults are counted"),
          config::integer("histogram_bound_us", &P::histogram_bound_us, "us", 100, 1000000, 20000,
                          "Latency histogram range; slower samples count as overflows"),
      }};
  return section;
}

RtThreadConfig to_thread_config(const LoopParams& params) {
  RtThreadConfig c;
  c.fifo_priority = params.fifo_priority;
  c.cpu = params.cpu;
  c.lock_memory = params.lock_memory;
  c.hold_cpu_dma_latency = params.hold_cpu_dma_latency;
  c.require_rt = params.require_rt;
  c.prefault_stack_bytes = static_cast<std::size_t>(params.prefault_stack_kib) * 1024U;
  c.prefault_heap_bytes = static_cast<std::size_t>(params.prefault_heap_kib) * 1024U;
  return c;
}

}  // namespace fsae::rt
