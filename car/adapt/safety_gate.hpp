#pragma once
// The watchdog's status and its age to control's gate (style.md §10, default-deny): driving is
// allowed only with a status of our layout version, no older than max_age_ns at `now_ns`, in
// the safety state Driving with autonomy permitted. Anything else (none read, stale, another
// state) is not allowed. Pure.

#include <cstdint>

#include "control/supervision/emergency_causes.hpp"
#include "msg/safety_records.hpp"

namespace fsae::car::adapt {

[[nodiscard]] control::supervision::SafetyGate to_safety_gate(bool have_status,
                                                              const msg::WatchdogStatus& status,
                                                              std::int64_t now_ns,
                                                              std::int64_t max_age_ns) noexcept;

}  // namespace fsae::car::adapt
