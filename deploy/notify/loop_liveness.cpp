#include "deploy/notify/loop_liveness.hpp"

namespace fsae::deploy {

bool LoopLiveness::earns_ping(const LoopSample& sample) noexcept {
  if (!have_last_) {
    have_last_ = true;
    last_ = sample;
    // Misses before the first sample (start-up, warm-up) are not held against the loop.
    return false;
  }
  const bool advanced = sample.cycle > last_.cycle;
  // A counter that went back is a new loop (or a torn read): treat it as a miss now.
  if (sample.deadline_misses != last_.deadline_misses || sample.cycle < last_.cycle) {
    missed_ever_ = true;
    last_miss_cycle_ = sample.cycle;
  }
  last_ = sample;
  const bool clean = !missed_ever_ || sample.cycle - last_miss_cycle_ >= clean_cycles_;
  return advanced && clean;
}

}  // namespace fsae::deploy
