#include "safety/trip_reason.hpp"

namespace fsae::safety {

const char* to_string(TripReason reason) noexcept {
  switch (reason) {
    case TripReason::none:
      return "none";
    case TripReason::base_stop:
      return "base_stop";
    case TripReason::base_link_lost:
      return "base_link_lost";
    case TripReason::base_go_dropped:
      return "base_go_dropped";
    case TripReason::control_dead:
      return "control_dead";
    case TripReason::control_stopped:
      return "control_stopped";
    case TripReason::control_frozen:
      return "control_frozen";
    case TripReason::control_emergency:
      return "control_emergency";
    case TripReason::dash_estop:
      return "dash_estop";
    case TripReason::self_check:
      return "self_check";
    case TripReason::arm_enable_dropped:
      return "arm_enable_dropped";
    case TripReason::hardware_mismatch:
      return "hardware_mismatch";
  }
  return "unknown";
}

CauseSet cause_bit(TripReason r) noexcept {
  return r == TripReason::none ? 0U : (1U << static_cast<unsigned>(r));
}

std::string cause_names(CauseSet causes, char separator) {
  std::string out;
  for (int i = static_cast<int>(TripReason::base_stop); i < kTripReasonCount; ++i) {
    const auto r = static_cast<TripReason>(i);
    if ((causes & cause_bit(r)) == 0U) continue;
    if (!out.empty()) out += separator;
    out += to_string(r);
  }
  return out.empty() ? "none" : out;
}

TripReason first_cause(CauseSet causes) noexcept {
  for (int i = static_cast<int>(TripReason::base_stop); i < kTripReasonCount; ++i) {
    const auto r = static_cast<TripReason>(i);
    if ((causes & cause_bit(r)) != 0U) return r;
  }
  return TripReason::none;
}

const char* to_string(ArmFault fault) noexcept {
  switch (fault) {
    case ArmFault::none:
      return "none";
    case ArmFault::released_early:
      return "released_early";
    case ArmFault::throttle_pressed:
      return "throttle_pressed";
    case ArmFault::cause_active:
      return "cause_active";
    case ArmFault::not_permitted:
      return "not_permitted";
  }
  return "unknown";
}

}  // namespace fsae::safety
