#include "safety/supervisor.hpp"

#include <cstddef>

namespace fsae::safety {

const char* to_string(State state) noexcept {
  switch (state) {
    case State::off:
      return "off";
    case State::arming:
      return "arming";
    case State::ready:
      return "ready";
    case State::driving:
      return "driving";
    case State::emergency:
      return "emergency";
  }
  return "unknown";
}

const char* to_string(Mode mode) noexcept {
  return mode == Mode::human_on_board ? "human_on_board" : "driverless";
}

const char* to_string(ArmStep step) noexcept {
  switch (step) {
    case ArmStep::idle:
      return "idle";
    case ArmStep::debounce:
      return "debounce";
    case ArmStep::hold:
      return "hold";
    case ArmStep::relay_settle:
      return "relay_settle";
    case ArmStep::confirm:
      return "confirm";
    case ArmStep::settle:
      return "settle";
    case ArmStep::wait_release:
      return "wait_release";
    case ArmStep::release_settle:
      return "release_settle";
  }
  return "unknown";
}

// Causes that hold whatever the state: a reset is accepted only when none is left.
CauseSet Supervisor::persistent_causes(const SupervisorInputs& in) noexcept {
  const std::int64_t now = in.now_ns;
  CauseSet causes = 0;
  if (in.base.stop) causes |= cause_bit(TripReason::base_stop);
  // Expired from the instant the timeout has passed since the heartbeat arrived, so the
  // first cycle at or after that instant trips (issue 5: after the timeout, never earlier,
  // and within timeout + 2 periods: waiting one cycle more would spend a whole period).
  s_.base_link_fresh =
      in.base.heartbeat_seen && now - in.base.last_heartbeat_ns < config_.base_timeout_ns;
  // In Off the mode is the one requested; from arming on it is latched (only Off may change it).
  const Mode mode = s_.state == State::off ? in.base.requested_mode : s_.mode;
  if (mode == Mode::driverless && !s_.base_link_fresh) {
    causes |= cause_bit(TripReason::base_link_lost);
  }

  const ControlInputs& c = in.control;
  if (!c.present || c.process == ControlProcess::dead) {
    s_.counter_seen = false;
    causes |= cause_bit(TripReason::control_dead);
  } else {
    // Any change counts as progress: a restarted control process starts its counter again.
    if (!s_.counter_seen || c.counter != s_.last_counter) {
      s_.counter_seen = true;
      s_.last_counter = c.counter;
      s_.counter_advanced_ns = now;
    }
    if (c.process == ControlProcess::stopped) {
      causes |= cause_bit(TripReason::control_stopped);
    } else if (now - s_.counter_advanced_ns > config_.control_timeout_ns) {
      causes |= cause_bit(TripReason::control_frozen);
    }
    if (c.emergency_code != 0) causes |= cause_bit(TripReason::control_emergency);
  }
  s_.control_emergency_code = c.present ? c.emergency_code : 0;
  if (in.panel.dash_estop) causes |= cause_bit(TripReason::dash_estop);
  if (!in.self_check_ok) causes |= cause_bit(TripReason::self_check);
  const ReadbackInputs& rb = in.readback;
  const bool disagrees = rb.wired && (rb.drive_power != s_.commanded_relay_closed ||
                                      rb.brake_applied != s_.commanded_brake_applied);
  if (disagrees && !s_.readback_disagrees) s_.readback_disagrees_since_ns = now;
  s_.readback_disagrees = disagrees;
  // A relay or valve switching takes a few ms: only a disagreement lasting the debounce counts.
  if (disagrees && now - s_.readback_disagrees_since_ns >= config_.readback_debounce_ns) {
    causes |= cause_bit(TripReason::hardware_mismatch);
  }
  return causes;
}

SupervisorOutputs Supervisor::step(const SupervisorInputs& in) noexcept {
  CauseSet causes = persistent_causes(in);
  // Withdrawn permission is a cause only while armed; in Off it just refuses arming.
  const bool armed =
      s_.state == State::arming || s_.state == State::ready || s_.state == State::driving;
  if (armed && s_.mode == Mode::driverless && s_.base_link_fresh && !in.base.arm_enable) {
    causes |= cause_bit(TripReason::arm_enable_dropped);
  }
  s_.causes = causes;
  switch (s_.state) {
    case State::off:
      step_off(in, causes);
      break;
    case State::arming:
      step_arming(in, causes);
      break;
    case State::ready:
      step_ready(in, causes);
      break;
    case State::driving:
      step_driving(in, causes);
      break;
    case State::emergency:
      step_emergency(in, causes);
      break;
  }
  s_.prev_go = in.base.go;
  s_.prev_reset = in.base.reset;
  const SupervisorOutputs out = outputs(in.now_ns);
  s_.commanded_relay_closed = out.relay_closed;
  s_.commanded_brake_applied = out.brake_applied;
  return out;
}

void Supervisor::step_off(const SupervisorInputs& in, CauseSet causes) noexcept {
  s_.mode = in.base.requested_mode;
  if (!in.panel.arm_button) {
    s_.need_arm_release = false;
    return;
  }
  if (s_.need_arm_release) return;
  const bool permitted = s_.mode == Mode::human_on_board || in.base.arm_enable;
  if (in.panel.throttle_pedal) {
    abort_arming(ArmFault::throttle_pressed, in.now_ns);
  } else if (causes != 0 || !permitted) {
    abort_arming(ArmFault::not_permitted, in.now_ns);
  } else {
    enter(State::arming, in.now_ns);
    next_step(ArmStep::debounce, in.now_ns);
  }
}

void Supervisor::step_arming(const SupervisorInputs& in, CauseSet causes) noexcept {
  const std::int64_t now = in.now_ns;
  if (causes != 0) {
    trip(first_cause(causes), now);
    return;
  }
  if (in.panel.throttle_pedal) {
    abort_arming(ArmFault::throttle_pressed, now);
    return;
  }
  const bool held = in.panel.arm_button;
  // Steps debounce..confirm need the button held throughout (the PIC's "AF 1").
  if (!held && s_.arm_step <= ArmStep::confirm) {
    abort_arming(ArmFault::released_early, now);
    return;
  }
  if (s_.arm_step == ArmStep::wait_release) {
    if (!held) next_step(ArmStep::release_settle, now);
    return;
  }
  if (s_.arm_step == ArmStep::release_settle) {
    if (step_done(now, config_.release_settle_ns)) {
      enter(State::ready, now);
      s_.ready_clear_since_ns = now;
    }
    return;
  }
  // The timed steps debounce (1) .. settle (5), each followed by the next.
  const std::int64_t durations[] = {config_.arm_debounce_ns, config_.arm_hold_ns,
                                    config_.relay_settle_ns, config_.arm_confirm_ns,
                                    config_.arm_settle_ns};
  const auto step = static_cast<std::size_t>(s_.arm_step);
  if (step_done(now, durations[step - 1])) next_step(static_cast<ArmStep>(step + 1), now);
}

void Supervisor::step_ready(const SupervisorInputs& in, CauseSet causes) noexcept {
  const std::int64_t now = in.now_ns;
  if (causes != 0) {
    trip(first_cause(causes), now);
    return;
  }
  // The ready delay counts time with the pedal released (design.md §5: "no throttle for at
  // least the ready delay"), so a press restarts it.
  if (in.panel.throttle_pedal) s_.ready_clear_since_ns = now;
  if (in.base.go && !s_.prev_go) {
    const bool waited = now - s_.ready_clear_since_ns >= config_.ready_delay_ns;
    if (s_.mode == Mode::driverless && waited && !in.panel.throttle_pedal) {
      enter(State::driving, now);
    } else {
      ++s_.rejected_go;  // GO must be cycled again: only a fresh rising edge counts
    }
  }
}

void Supervisor::step_driving(const SupervisorInputs& in, CauseSet causes) noexcept {
  if (causes != 0) {
    trip(first_cause(causes), in.now_ns);
  } else if (!in.base.go) {
    trip(TripReason::base_go_dropped, in.now_ns);
  }
}

void Supervisor::step_emergency(const SupervisorInputs& in, CauseSet causes) noexcept {
  if (!in.base.reset || s_.prev_reset) return;
  if (causes != 0) {
    ++s_.rejected_reset;
    return;
  }
  enter(State::off, in.now_ns);
  s_.need_arm_release = true;
}

void Supervisor::enter(State next, std::int64_t now_ns) noexcept {
  s_.state = next;
  s_.state_since_ns = now_ns;
  s_.arm_step = ArmStep::idle;  // arming sets its first step right after
}

void Supervisor::trip(TripReason reason, std::int64_t now_ns) noexcept {
  enter(State::emergency, now_ns);
  s_.trip_reason = reason;
  ++s_.trips;
}

void Supervisor::abort_arming(ArmFault fault, std::int64_t now_ns) noexcept {
  enter(State::off, now_ns);
  s_.last_arm_fault = fault;
  s_.need_arm_release = true;
  ++s_.arm_aborts;
}

void Supervisor::next_step(ArmStep step, std::int64_t now_ns) noexcept {
  s_.arm_step = step;
  s_.step_since_ns = now_ns;
}

bool Supervisor::step_done(std::int64_t now_ns, std::int64_t duration_ns) const noexcept {
  return now_ns - s_.step_since_ns >= duration_ns;
}

SupervisorOutputs Supervisor::outputs(std::int64_t now_ns) const noexcept {
  SupervisorOutputs out;
  switch (s_.state) {
    case State::off:
      break;
    case State::arming:
      out.relay_closed = s_.arm_step >= ArmStep::relay_settle;
      break;
    case State::ready:
      out.relay_closed = true;
      out.brake_applied = s_.mode == Mode::driverless;
      break;
    case State::driving:
      out.relay_closed = true;
      out.brake_applied = false;
      out.driving_allowed = true;
      break;
    case State::emergency:
      out.alarm = now_ns - s_.state_since_ns < config_.emergency_alarm_ns;
      break;
  }
  return out;
}

}  // namespace fsae::safety
