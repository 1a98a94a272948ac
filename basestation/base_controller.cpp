#include "basestation/base_controller.hpp"

#include "safety/heartbeat_wire.hpp"

namespace fsae::basestation {

const char* to_string(Pending p) noexcept {
  switch (p) {
    case Pending::none:
      return "none";
    case Pending::go:
      return "go";
    case Pending::no_go:
      return "no_go";
    case Pending::arm:
      return "arm";
    case Pending::disarm:
      return "disarm";
    case Pending::reset:
      return "reset";
    case Pending::mode:
      return "mode";
    case Pending::clear_stop:
      return "clear_stop";
    case Pending::quit:
      return "quit";
  }
  return "unknown";
}

Pending BaseController::pending(std::int64_t now_ns) const noexcept {
  if (pending_ == Pending::none) return Pending::none;
  return now_ns - pending_since_ns_ <= config_.confirm_timeout_ns ? pending_ : Pending::none;
}

void BaseController::stop() noexcept {
  stopped_ = true;
  go_ = false;
  pending_ = Pending::none;
}

void BaseController::key(char c, std::int64_t now_ns) noexcept {
  if (c == ' ' || c == 's') {
    stop();
    return;
  }
  if (c == 'y') {
    confirm(now_ns);
    return;
  }
  Pending next = Pending::none;
  switch (c) {
    case 'G':
      next = Pending::go;
      break;
    case 'N':
      next = Pending::no_go;
      break;
    case 'A':
      next = Pending::arm;
      break;
    case 'D':
      next = Pending::disarm;
      break;
    case 'R':
      next = Pending::reset;
      break;
    case 'H':
      next = Pending::mode;
      break;
    case 'C':
      next = Pending::clear_stop;
      break;
    case 'Q':
      next = Pending::quit;
      break;
    default:
      break;  // anything else cancels a pending command
  }
  pending_ = next;
  pending_since_ns_ = now_ns;
}

void BaseController::confirm(std::int64_t now_ns) noexcept {
  const Pending p = pending(now_ns);
  pending_ = Pending::none;
  // While stopped only clearing the STOP (and quitting) is possible.
  if (stopped_ && p != Pending::clear_stop && p != Pending::quit) return;
  switch (p) {
    case Pending::go:
      go_ = true;
      break;
    case Pending::no_go:
      go_ = false;
      break;
    case Pending::arm:
      arm_enable_ = true;
      break;
    case Pending::disarm:
      arm_enable_ = false;
      break;
    case Pending::reset:
      reset_until_ns_ = now_ns + config_.reset_pulse_ns;
      break;
    case Pending::mode:
      human_ = !human_;
      break;
    case Pending::clear_stop:
      stopped_ = false;
      go_ = false;
      arm_enable_ = false;
      break;
    case Pending::quit:
      quit_ = true;
      stop();
      break;
    case Pending::none:
      break;
  }
}

std::uint16_t BaseController::flags(std::int64_t now_ns) const noexcept {
  namespace f = safety::flags;
  std::uint16_t bits = 0;
  if (go_) bits |= f::go;
  if (arm_enable_) bits |= f::arm_enable;
  if (now_ns < reset_until_ns_) bits |= f::reset;
  if (human_) bits |= f::human_on_board;
  return bits;
}

Send BaseController::poll(std::int64_t now_ns) noexcept {
  // A STOP goes out at once, not at the next period.
  if (stopped_ && !sent_stop_now_) {
    sent_stop_now_ = true;
    sent_any_ = true;
    next_send_ns_ = now_ns + config_.period_ns;
    return Send::stop;
  }
  if (!stopped_) sent_stop_now_ = false;
  if (sent_any_ && now_ns < next_send_ns_) return Send::nothing;
  // Releases on a fixed grid, so polling jitter does not lower the average rate; after a
  // stall the grid restarts instead of sending a burst.
  next_send_ns_ = sent_any_ ? next_send_ns_ + config_.period_ns : now_ns + config_.period_ns;
  if (next_send_ns_ <= now_ns) next_send_ns_ = now_ns + config_.period_ns;
  sent_any_ = true;
  return stopped_ ? Send::stop : Send::heartbeat;
}

}  // namespace fsae::basestation
