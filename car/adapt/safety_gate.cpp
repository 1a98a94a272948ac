#include "car/adapt/safety_gate.hpp"

#include "safety/supervisor.hpp"

namespace fsae::car::adapt {

control::supervision::SafetyGate to_safety_gate(bool have_status, const msg::WatchdogStatus& status,
                                                std::int64_t now_ns,
                                                std::int64_t max_age_ns) noexcept {
  control::supervision::SafetyGate g;
  if (!have_status || status.version != msg::WatchdogStatus::kVersion) return g;
  const std::int64_t age_ns = now_ns - status.stamp_ns;
  // A status stamped in the future is as untrustworthy as an old one.
  if (age_ns < 0 || age_ns > max_age_ns) return g;
  g.driving_allowed = status.state == static_cast<std::uint8_t>(safety::State::driving) &&
                      status.driving_allowed != 0;
  return g;
}

}  // namespace fsae::car::adapt
