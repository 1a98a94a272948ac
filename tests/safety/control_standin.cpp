// A stand-in for the control loop's heartbeat (until fsae-control writes it): attaches to the
// watchdog's segment and writes ControlHeartbeat at 1 kHz, the counter +1 each time.
// SIGUSR1 freezes the counter (a stuck loop that still runs); SIGUSR2 lets it advance again.
//   safety_control_standin SHM_NAME [EMERGENCY_CODE]
#include <sched.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "ipc/shm_segment.hpp"
#include "msg/safety_segment.hpp"
#include "rt/clock.hpp"

namespace {
volatile sig_atomic_t g_frozen = 0;
extern "C" void freeze(int) {
  g_frozen = 1;
}
extern "C" void thaw(int) {
  g_frozen = 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SHM_NAME [EMERGENCY_CODE]\n", argv[0]);
    return 2;
  }
  ::signal(SIGUSR1, freeze);
  ::signal(SIGUSR2, thaw);
  // The control loop it stands for runs SCHED_FIFO 80 (rt/loop_params.cpp); on a busy machine
  // a SCHED_OTHER writer misses the 30 ms heartbeat timeout and the watchdog rightly trips.
  // Without permission it stays SCHED_OTHER.
  sched_param sp{};
  sp.sched_priority = 80;
  (void)::sched_setscheduler(0, SCHED_FIFO, &sp);
  try {
    auto shm = fsae::ipc::ShmObject<fsae::msg::SafetyShm>::attach(argv[1], std::chrono::seconds(5));
    fsae::msg::ControlHeartbeat hb{};
    hb.version = fsae::msg::ControlHeartbeat::kVersion;
    hb.pid = ::getpid();
    hb.emergency_code = argc > 2 ? static_cast<std::uint32_t>(std::atoi(argv[2])) : 0U;
    std::int64_t t = fsae::rt::monotonic_now_ns();
    for (;;) {
      if (g_frozen == 0) ++hb.counter;
      hb.stamp_ns = fsae::rt::monotonic_now_ns();
      shm->control.store(hb);
      t += 1'000'000;
      fsae::rt::sleep_until_ns_blocking(t);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "safety_control_standin: %s\n", e.what());
    return 1;
  }
}
