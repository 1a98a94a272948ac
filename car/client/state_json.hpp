#pragma once
// The vehicle state and the watchdog status as JSON, with enums by name, for `fsae-control ctl
// status` and fsae-operator's /api/state (operator/API.md names the fields: msg's own names).
// Pure: time is an argument.

#include <cstdint>
#include <nlohmann/json.hpp>

#include "msg/safety_records.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::car::client {

// Every field of msg::VehicleState, plus age_s = now_ns - stamp_ns.
[[nodiscard]] nlohmann::ordered_json vehicle_state_json(const msg::VehicleState& s,
                                                        std::int64_t now_ns);

// Every field of msg::WatchdogStatus; state, trip_reason, arm_step, mode, last_arm_fault and
// control_process by name; link_quality in 0..1. link_rtt_ms is the round trip the base station
// measured and reports in its heartbeats, null before it has measured one.
[[nodiscard]] nlohmann::ordered_json watchdog_status_json(const msg::WatchdogStatus& w,
                                                          std::int64_t now_ns);

}  // namespace fsae::car::client
