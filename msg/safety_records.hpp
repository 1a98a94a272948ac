#pragma once
// The two records the watchdog shares with other processes (design.md §4: trivially copyable,
// versioned, size-asserted, stamped, units in names). They travel in ipc::Seqlock cells of the
// watchdog's segment (msg/safety_segment.hpp); this header depends on nothing, so the control
// process, the operator and the tests can use the types alone. The enums the small fields
// carry (state, trip reason, arm step...) are the supervisor's, in safety/.

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace fsae::msg {

// Written by the control loop once per cycle, read by the watchdog.
struct ControlHeartbeat {
  static constexpr std::uint32_t kVersion = 1;
  std::uint32_t version;
  std::int32_t pid;              // the writer, so the watchdog can tell dead from stopped
  std::uint64_t counter;         // +1 every cycle; a frozen counter is a stuck loop
  std::int64_t stamp_ns;         // CLOCK_MONOTONIC at the write
  std::int64_t cycle_time_ns;    // the loop's last compute time, for the operator
  std::uint32_t emergency_code;  // 0 = none; else control's reason (fence post, stale sensor...)
  std::uint32_t reserved;
};
static_assert(std::is_trivially_copyable_v<ControlHeartbeat>);
static_assert(sizeof(ControlHeartbeat) == 40, "shared layout: bump kVersion on change");

// Written by the watchdog every cycle; control gates throttle on driving_allowed.
struct WatchdogStatus {
  static constexpr std::uint32_t kVersion = 5;     // 5: link_rtt_ns; 4: the hardware read-back
  static constexpr std::size_t kLinkResults = 12;  // safety::kRxResultCount (asserted there)
  std::uint32_t version;
  std::int32_t watchdog_pid;
  std::int64_t stamp_ns;
  std::uint64_t cycles;
  std::uint8_t state;        // safety::State
  std::uint8_t trip_reason;  // safety::TripReason that latched the (last) Emergency
  std::uint8_t arm_step;     // safety::ArmStep
  std::uint8_t mode;         // safety::Mode
  std::uint32_t causes;      // safety::CauseSet now
  std::uint8_t relay_closed;
  std::uint8_t brake_applied;
  std::uint8_t alarm;
  std::uint8_t driving_allowed;  // the one "may drive" name (was autonomy_permitted: layout kept)
  std::uint8_t last_arm_fault;   // safety::ArmFault
  std::uint8_t control_process;  // safety::ControlProcess
  std::uint16_t link_quality_permille;
  std::uint32_t trips;
  std::uint32_t arm_aborts;
  std::uint32_t rejected_go;
  std::uint32_t rejected_reset;
  std::uint32_t control_emergency_code;
  // What the safety hardware did, from its sense lines (safety::ReadbackInputs), read this
  // cycle; readback_wired = 0: no sense lines, the other two mean nothing.
  std::uint8_t readback_wired;
  std::uint8_t drive_power_sense;
  std::uint8_t brake_sense;  // 1 = brake applied
  std::uint8_t reserved;
  std::uint64_t link_accepted;
  std::uint64_t link_dropped;
  std::int64_t state_since_ns;  // the cycle that entered the current state (its outputs too)
  // Arrival (CLOCK_MONOTONIC) of the newest valid base heartbeat: the heartbeat timeout runs
  // from here; 0 before the first.
  std::int64_t last_heartbeat_ns;
  std::uint64_t link_by_result[kLinkResults];  // datagrams per safety::RxResult, accepted or not
  // The base station's round trip as it reports it in its heartbeats (0 = not measured).
  std::int64_t link_rtt_ns;
};
static_assert(std::is_trivially_copyable_v<WatchdogStatus>);
// v4 took the read-back from the reserved word: same size, new layout (kVersion bumped).
static_assert(sizeof(WatchdogStatus) == 200, "shared layout: bump kVersion on change");
static_assert(offsetof(WatchdogStatus, readback_wired) == 60 &&
                  offsetof(WatchdogStatus, link_accepted) == 64,
              "shared layout v4: bump kVersion on change");

}  // namespace fsae::msg
