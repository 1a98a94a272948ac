#pragma once
// Link health of the low-level Arduino, for the control loop: pure, time passed in, no
// allocation, no clock. Feed it what the parser emits (with the reader's rx time) and ask
// step(now) once per loop period.
//
// Policy (research/original-system.md §2.4, §6.2, §8.2 item 11):
// - link_lost: true until the first ACK, and whenever the last ACK is more than
//   ack_timeout_ns old. The original host tripped after > 0.3 s without an ACK, checked only
//   after the first ACK. Here "more than" is kept (exactly the timeout is still fresh), and
//   link_lost is default-deny from start-up, but an emergency is requested on timeout only
//   once an ACK has been seen (at start-up the car is not yet driving; not driving is the
//   safe state, and the loop must not drive while link_lost).
// - Emergency request (latched until reset()) on:
//     ER1 emergency brake active: the Arduino has latched full brake and ignores throttle and
//         brake commands; driving on would fight it. The original only logged it.
//     ER2 watchdog and ER5 command timeout: as the original (Trip 10).
//     ER4 steering driver fault and ER6 steering sensor out of range: steering is gone, and
//         the firmware itself latches its emergency brake on both. The original only logged
//         ER4 (its trip was commented out) and ignored ER6.
//     a status block reporting "Emergency brake: 1": the same latch as ER1, seen even when
//         the one-shot ER1 line was lost.
//     an unexpected "Finished booting" after the first ACK: the Arduino reset (brown-out, USB
//         re-enumeration) and lost its steering target and latches.
// - Not an emergency: ER0 (one over-long command was ignored; our encoder never sends one, so
//   it means line noise, and the next 50 ms frame replaces it) and ER3 (the servo-protection
//   release of a brake held for 8 s; it matters only when standing still on the brake and is
//   counted for the operator). Both are counted per code.

#include <array>
#include <cstdint>

#include "drivers/lowlevel/lowlevel_messages.hpp"

namespace fsae::drivers::lowlevel {

struct LinkMonitorConfig {
  std::int64_t ack_timeout_ns = 300'000'000;  // the original host's 0.3 s
};

enum class EmergencyCause : std::uint8_t {
  none = 0,
  ack_timeout,
  error_code,  // see LinkHealth::cause_code
  unexpected_boot,
  status_emergency_brake,
};

[[nodiscard]] const char* to_string(EmergencyCause cause) noexcept;

// Health flags read false when healthy (style.md §10).
struct LinkHealth {
  bool link_lost = true;
  bool emergency_requested = false;
  EmergencyCause cause = EmergencyCause::none;         // the first cause since the last reset()
  ErrorCode cause_code = ErrorCode::command_too_long;  // valid when cause == error_code
  std::int64_t ack_age_ns = -1;                        // now - last ACK; -1 before the first ACK
  std::uint64_t acks = 0;
  std::uint64_t boots = 0;
  std::array<std::uint64_t, kErrorCodeCount> errors_by_code{};
};

// True for the ER codes that demand an emergency request (the policy above).
[[nodiscard]] bool demands_emergency(ErrorCode code) noexcept;

class LinkMonitor {
 public:
  explicit LinkMonitor(const LinkMonitorConfig& config) noexcept : config_(config) {}

  void on_ack(const Ack& ack, std::int64_t rx_time_ns) noexcept;
  void on_error(const ErrorReport& report, std::int64_t rx_time_ns) noexcept;
  void on_boot(std::int64_t rx_time_ns) noexcept;
  void on_status(const Status& status, std::int64_t rx_time_ns) noexcept;

  // Updates link_lost and the ACK timeout emergency for time now_ns and returns the health.
  const LinkHealth& step(std::int64_t now_ns) noexcept;

  // Clears a latched emergency (an explicit operator reset). It latches again at the next
  // step() if the ACK is still stale.
  void reset() noexcept;

  [[nodiscard]] const LinkHealth& health() const noexcept { return health_; }

 private:
  void request(EmergencyCause cause, ErrorCode code = ErrorCode::command_too_long) noexcept;

  LinkMonitorConfig config_;
  LinkHealth health_;
  bool seen_ack_ = false;
  std::int64_t last_ack_ns_ = 0;
};

}  // namespace fsae::drivers::lowlevel
