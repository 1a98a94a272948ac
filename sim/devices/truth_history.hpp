#pragma once
// The recent true state, sampled at the vehicle's rate, so that device models with latency can
// report the state of an earlier instant. Fixed capacity; nothing allocated after construction.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace fsae::sim {

struct Truth {
  std::int64_t time_ns = 0;
  double east_m = 0, north_m = 0, up_m = 0;
  double yaw_rad = 0;  // ENU heading, counter-clockwise from east
  double ve_mps = 0, vn_mps = 0;
  double yaw_rate_radps = 0;
  double ax_body_mps2 = 0, ay_body_mps2 = 0;
  double pitch_rad = 0, roll_rad = 0;  // of the road surface under the car
};

class TruthHistory {
 public:
  explicit TruthHistory(std::size_t capacity) : ring_(capacity) {}

  void push(const Truth& t) {
    ring_[head_] = t;
    head_ = (head_ + 1) % ring_.size();
    size_ = std::min(size_ + 1, ring_.size());
  }
  void clear() { size_ = 0; }
  [[nodiscard]] bool empty() const { return size_ == 0; }
  [[nodiscard]] const Truth& latest() const { return at(size_ - 1); }

  // The sample nearest at or before time_ns (the oldest one if time_ns is older still).
  [[nodiscard]] const Truth& at_or_before(std::int64_t time_ns) const {
    std::size_t lo = 0, hi = size_;  // binary search over the chronological order
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      if (at(mid).time_ns <= time_ns)
        lo = mid;
      else
        hi = mid;
    }
    return at(lo);
  }

 private:
  // i-th oldest sample. Precondition: i < size_.
  [[nodiscard]] const Truth& at(std::size_t i) const {
    return ring_[(head_ + ring_.size() - size_ + i) % ring_.size()];
  }
  std::vector<Truth> ring_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace fsae::sim
