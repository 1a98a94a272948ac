#pragma once
// The settings every process test gives fsae-control against fsae-sim, in one place: the tests
// run as any user on a shared 2-core machine, so no FIFO priorities, locked memory or DMA
// latency hold unless a test asks for them; the simulator's GPS sends fixes at 10 Hz; and
// the start-up waits scale with the build, because a sanitized simulator answers its start-up
// commands several times slower and its lidar thread (ray casting every scan) falls furthest
// behind on a loaded machine (CI, 2026-12-21, ASan under a load of 16: SetParameter unanswered
// for 3 x 2.5 s, and one lidar start-up over the default 10 s).

#include <algorithm>
#include <string>
#include <vector>

namespace fsae::test {

#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
inline constexpr int kSanitizedSlowdown = 5;
#else
inline constexpr int kSanitizedSlowdown = 1;
#endif

enum class TestPriorities { none, as_configured };

// "--set", "key=value" pairs, to append after fsae-control's --devices argument.
inline std::vector<std::string> control_test_sets(
    TestPriorities priorities = TestPriorities::none) {
  const double slow = kSanitizedSlowdown;
  std::vector<std::string> kv = {
      "drivers.links.gps_fix_interval_ms=100",
      "drivers.links.gps_reply_timeout_s=" + std::to_string(0.5 * slow),
      "drivers.xsens.reply_timeout_s=" + std::to_string(0.5 * slow),
      "drivers.ibeo.reply_timeout_s=" + std::to_string(std::min(10.0, 1.0 * slow)),
      "car.app.startup_timeout_s=" + std::to_string(10.0 * slow)};
  if (priorities == TestPriorities::none) {
    kv.insert(kv.end(),
              {"loop.fifo_priority=0", "loop.lock_memory=false", "loop.hold_cpu_dma_latency=false",
               "drivers.readers.gps_priority=0", "drivers.readers.imu_priority=0",
               "drivers.readers.lidar_priority=0", "drivers.readers.lowlevel_priority=0"});
  }
  std::vector<std::string> args;
  for (std::string& s : kv) args.insert(args.end(), {"--set", std::move(s)});
  return args;
}

}  // namespace fsae::test
