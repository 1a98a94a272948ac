#pragma once
// The one client of fsae-control's segment (msg::ControlShm) and of the watchdog's status
// (msg::SafetyShm), for `fsae-control ctl` and fsae-operator. It reads the vehicle state
// (seqlock), sends an OperatorCommand through the command ring and waits for the reply with
// its seq, and publishes a map through the slot the car is not driving. The car never depends
// on a client: a client only reads cells and pushes into a ring the loop drains when it likes.
// Host side: attaching and sending block (bounded); never call them from the loop. A restarted
// control or watchdog creates a new segment: a client whose state stops ageing reattaches.

#include <chrono>
#include <cstdint>
#include <string>

#include "ipc/shm_segment.hpp"
#include "msg/control_segment.hpp"
#include "msg/safety_segment.hpp"

namespace fsae::car::client {

struct CommandOutcome {
  enum class Kind {
    answered,   // `reply` holds control's answer to this command's seq
    ring_full,  // the command ring was full: the loop is not draining it
    timed_out,  // no reply within the timeout
  };
  Kind kind = Kind::timed_out;
  std::uint32_t seq = 0;
  msg::OperatorReply reply{};  // text NUL-terminated when answered

  [[nodiscard]] bool accepted() const {
    return kind == Kind::answered &&
           reply.refusal == static_cast<std::uint8_t>(msg::Refusal::accepted);
  }
  [[nodiscard]] msg::Refusal refusal() const { return static_cast<msg::Refusal>(reply.refusal); }
  [[nodiscard]] std::string text() const { return kind == Kind::answered ? reply.text : ""; }
};

class ControlClient {
 public:
  // Blocking up to attach_wait. Throws ipc::ShmError: no segment of that name, or another
  // layout (the message names both versions); lock_file "" = default_lock_file(shm_name).
  explicit ControlClient(const std::string& shm_name, const std::string& lock_file = "",
                         std::chrono::milliseconds attach_wait = {});

  // False while control has not stored a state yet (or the read kept tearing).
  [[nodiscard]] bool try_read_state(msg::VehicleState& out) const;
  // True until the first state is stored; a false try_read_state with this false is a store
  // in progress or a writer that died mid-store.
  [[nodiscard]] bool state_never_written() const { return shm_->state.never_written(); }
  // The latest lidar scan for displays; false before the first.
  [[nodiscard]] bool try_read_scan(msg::ScanSnapshot& out) const;

  // Blocking up to timeout_s: takes the ring (CommandLock), numbers the command, drops replies
  // left by senders that gave up, pushes, waits for the reply with its seq. `c.version`,
  // `seq` and `sent_ns` are filled in. Throws std::runtime_error when the lock is not had.
  [[nodiscard]] CommandOutcome send_blocking(msg::OperatorCommand c, double timeout_s);

  // Writes `map` into the slot the car is not driving (generation g is driven from slot
  // g % 2 and the sender alternates, so g + 1 goes into the other) and sends load_map.
  [[nodiscard]] CommandOutcome load_map_blocking(const msg::Map& map, double timeout_s);

  [[nodiscard]] const std::string& shm_name() const { return shm_name_; }

 private:
  [[nodiscard]] CommandOutcome send_locked(msg::OperatorCommand& c, double timeout_s);

  std::string shm_name_;
  std::string lock_file_;
  ipc::ShmObject<msg::ControlShm> shm_;
};

// The watchdog's status as it publishes it: read only.
class SafetyClient {
 public:
  // Throws ipc::ShmError like ControlClient.
  explicit SafetyClient(const std::string& shm_name, std::chrono::milliseconds attach_wait = {});
  [[nodiscard]] bool try_read_status(msg::WatchdogStatus& out) const;

 private:
  std::string shm_name_;
  ipc::ShmObject<msg::SafetyShm> shm_;
};

}  // namespace fsae::car::client
