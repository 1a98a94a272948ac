#pragma once
// When the low-level writer sends (pure, time passed in; the writer thread applies it).
// - A new command is sent as soon as the writer sees it: the loop wakes the writer after each
//   push (wake_signal.hpp), so a command leaves within the wake-up latency, not at the next
//   50 ms boundary.
// - Without a new command the newest one is repeated every resend_period_ns while it is fresh,
//   so a loop slower than the firmware's timeout still holds the car (the original host sent
//   every 50 ms).
// - A command older than stale_after_ns (from its issued_ns) is never sent: a dead or stuck
//   loop then leaves the link silent and the firmware's own command timeout brakes the car.
//   Exactly stale_after_ns old is still fresh.
// - A command the encoder would refuse is dropped once and never retried (counted).

#include <cstdint>
#include <optional>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "msg/actuator_command.hpp"

namespace fsae::drivers {

struct SendPolicyConfig {
  std::int64_t stale_after_ns = 0;
  std::int64_t resend_period_ns = 0;
};

struct SendDecision {
  bool send = false;
  bool stale = false;       // a command exists but is too old (or none was ever given)
  bool first_send = false;  // this command's first send (a repeat carries old stamps)
  lowlevel::ActuatorCommand command{};
  msg::ActuatorCommand source{};  // the ring item it came from (stamps for latency)
  std::int64_t next_wake_ns = 0;  // when to decide again if no new command arrives
};

class LowLevelSendPolicy {
 public:
  explicit LowLevelSendPolicy(const SendPolicyConfig& config) noexcept : config_(config) {}

  // The newest command drained from the ring (call before decide()).
  void on_command(const msg::ActuatorCommand& command) noexcept {
    latest_ = command;
    unsent_ = true;
  }

  // What to do at now_ns. A decision to send is assumed carried out (on_rejected() undoes it).
  [[nodiscard]] SendDecision decide(std::int64_t now_ns) noexcept {
    SendDecision d;
    d.next_wake_ns = now_ns + config_.resend_period_ns;
    if (!latest_) {
      d.stale = true;
      return d;
    }
    const std::int64_t stale_at = latest_->issued_ns + config_.stale_after_ns;
    if (now_ns > stale_at) {
      d.stale = true;
      unsent_ = false;
      return d;
    }
    const bool due = unsent_ || now_ns - last_sent_ns_ >= config_.resend_period_ns;
    if (due) {
      d.send = true;
      d.first_send = unsent_;
      d.source = *latest_;
      d.command = {latest_->steer_cmd, latest_->throttle_cmd, latest_->brake_cmd};
      last_sent_ns_ = now_ns;
      unsent_ = false;
      d.next_wake_ns = now_ns + config_.resend_period_ns;
    } else {
      d.next_wake_ns = last_sent_ns_ + config_.resend_period_ns;
    }
    // Wake once more just past the staleness limit: the decision then turns silent.
    if (stale_at + 1 < d.next_wake_ns) d.next_wake_ns = stale_at + 1;
    return d;
  }

  // The encoder refused the command just decided: forget it so it is never retried.
  void on_rejected() noexcept { latest_.reset(); }

 private:
  SendPolicyConfig config_;
  std::optional<msg::ActuatorCommand> latest_;
  bool unsent_ = false;
  std::int64_t last_sent_ns_ = 0;
};

}  // namespace fsae::drivers
