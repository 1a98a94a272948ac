#pragma once
// The watchdog's shared-memory segment: the control loop's heartbeat (control writes) and the
// watchdog's status (watchdog writes; control gates throttle on it, the operator displays it).
// The watchdog creates it at start-up, replacing a stale one; both cells are single-writer
// seqlocks, so no lock lives in shared memory. A segment layout is made of ipc's header-only
// cells, the one thing msg/ includes from the project.

#include <cstdint>

#include "ipc/seqlock.hpp"
#include "msg/safety_records.hpp"

namespace fsae::msg {

struct SafetyShm {
  static constexpr std::uint32_t kLayoutVersion =
      1000 * ControlHeartbeat::kVersion + WatchdogStatus::kVersion;
  ipc::Seqlock<ControlHeartbeat> control;
  ipc::Seqlock<WatchdogStatus> watchdog;
};

inline constexpr const char* kDefaultSafetyShmName = "/fsae_safety";

}  // namespace fsae::msg
