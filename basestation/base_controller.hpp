#pragma once
// What the base station sends, decided from the operator's keys, the stop button and the time.
// Pure: no terminal, socket or clock; the main loop feeds it and sends what it says.
//
// STOP is one key (space or 's'), the GPIO button or `fsae-basestation stop`, and takes effect
// at once: from then on only STOP datagrams go out, never a heartbeat, until the operator
// clears it. GO, arm permission, reset, mode and clearing a STOP are deliberate: an upper-case
// letter, then 'y' within the confirmation timeout; any other key cancels.
//   G y  GO on         N y  GO off (no-go)        R y  reset (a pulse on the reset flag)
//   A y  arm permission on       D y  arm permission off (disarm)
//   H y  toggle human-on-board mode                 C y  clear STOP (GO and arm off)
//   Q y  quit (sends STOP first)
// On/off commands rather than toggles: repeating one is harmless, whatever came before.

#include <cstdint>

namespace fsae::basestation {

struct ControllerConfig {
  std::int64_t period_ns;           // heartbeat (and STOP repeat) period
  std::int64_t confirm_timeout_ns;  // time allowed between the letter and 'y'
  std::int64_t reset_pulse_ns;      // how long the reset flag stays set
};

enum class Send : std::uint8_t { nothing = 0, heartbeat = 1, stop = 2 };

enum class Pending : std::uint8_t { none, go, no_go, arm, disarm, reset, mode, clear_stop, quit };
[[nodiscard]] const char* to_string(Pending p) noexcept;

class BaseController {
 public:
  explicit BaseController(const ControllerConfig& config) noexcept : config_(config) {}

  void key(char c, std::int64_t now_ns) noexcept;
  void stop() noexcept;  // the button, a signal, or the `stop` command

  // Called every poll; says what to send now (at most one datagram per period, the first at
  // once). flags() is valid when it says heartbeat.
  [[nodiscard]] Send poll(std::int64_t now_ns) noexcept;

  [[nodiscard]] std::uint16_t flags(std::int64_t now_ns) const noexcept;
  [[nodiscard]] bool stopped() const noexcept { return stopped_; }
  [[nodiscard]] bool quit_requested() const noexcept { return quit_; }
  [[nodiscard]] bool go() const noexcept { return go_; }
  [[nodiscard]] bool arm_enable() const noexcept { return arm_enable_; }
  [[nodiscard]] bool human_on_board() const noexcept { return human_; }
  [[nodiscard]] Pending pending(std::int64_t now_ns) const noexcept;

 private:
  void confirm(std::int64_t now_ns) noexcept;

  ControllerConfig config_;
  bool stopped_ = false;
  bool quit_ = false;
  bool go_ = false;
  bool arm_enable_ = false;
  bool human_ = false;
  bool sent_any_ = false;
  bool sent_stop_now_ = false;  // the immediate STOP of this stop episode went out
  std::int64_t next_send_ns_ = 0;
  std::int64_t reset_until_ns_ = 0;
  Pending pending_ = Pending::none;
  std::int64_t pending_since_ns_ = 0;
};

}  // namespace fsae::basestation
