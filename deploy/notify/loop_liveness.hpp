#pragma once
// When a loop earns a systemd watchdog ping (pure: the caller samples, this decides). The rule:
// the loop's cycle counter advanced since the last sample, and no deadline miss happened in the
// last `clean_cycles` cycles. A loop that stalls, or keeps missing its deadlines, stops earning
// pings, and after WatchdogSec= systemd kills and restarts it (a restart never re-arms: the
// watchdog starts in Off).

#include <cstdint>

namespace fsae::deploy {

struct LoopSample {
  std::uint64_t cycle = 0;            // cycles run so far
  std::uint64_t deadline_misses = 0;  // cycles whose work ended after the next release
};

class LoopLiveness {
 public:
  explicit LoopLiveness(std::uint64_t clean_cycles) noexcept : clean_cycles_(clean_cycles) {}

  // True when this sample earns a ping. The first sample only sets the baseline (false).
  [[nodiscard]] bool earns_ping(const LoopSample& sample) noexcept;

 private:
  std::uint64_t clean_cycles_;
  bool have_last_ = false;
  LoopSample last_;
  std::uint64_t last_miss_cycle_ = 0;
  bool missed_ever_ = false;
};

}  // namespace fsae::deploy
