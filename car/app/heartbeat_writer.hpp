#pragma once
// The control loop's side of the watchdog's segment: one ControlHeartbeat per cycle.
// ControlHeartbeat is the record the loop keeps and advances (the counter advancing is what
// tells the watchdog the loop runs); ControlHeartbeatWriter attaches before the loop (it may
// wait for the watchdog to create the segment) for the loop-only job; the whole job attaches
// through SafetyWatch (safety_watch.hpp), which follows a restarted watchdog.

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>

#include "ipc/shm_segment.hpp"
#include "msg/safety_segment.hpp"

namespace fsae::car {

class HeartbeatBeat {
 public:
  HeartbeatBeat() noexcept {
    heartbeat_.version = msg::ControlHeartbeat::kVersion;
    heartbeat_.pid = static_cast<std::int32_t>(::getpid());
  }

  // RT: once per loop cycle, one seqlock store.
  void beat_rt(msg::SafetyShm& shm, std::int64_t now_ns, std::int64_t cycle_time_ns,
               std::uint32_t emergency_code = 0) noexcept {
    ++heartbeat_.counter;
    heartbeat_.stamp_ns = now_ns;
    heartbeat_.cycle_time_ns = cycle_time_ns;
    heartbeat_.emergency_code = emergency_code;
    shm.control.store(heartbeat_);
  }

 private:
  msg::ControlHeartbeat heartbeat_{};
};

class ControlHeartbeatWriter {
 public:
  // Throws ipc::ShmError naming the segment when it does not appear within `wait_for` or has
  // another layout (a watchdog of another version).
  explicit ControlHeartbeatWriter(const std::string& shm_name,
                                  std::chrono::milliseconds wait_for = std::chrono::seconds(5))
      : shm_(ipc::ShmObject<msg::SafetyShm>::attach(shm_name, wait_for)) {}

  // RT: once per loop cycle.
  void beat_rt(std::int64_t now_ns, std::int64_t cycle_time_ns,
               std::uint32_t emergency_code = 0) noexcept {
    beat_.beat_rt(*shm_, now_ns, cycle_time_ns, emergency_code);
  }

 private:
  ipc::ShmObject<msg::SafetyShm> shm_;
  HeartbeatBeat beat_;
};

}  // namespace fsae::car
