// Operator commands (issue 13 item 3): every one answered, a refusal with its reason and a text
// naming what was wrong; modes change here and nowhere else.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "car/cycle/cycle_state.hpp"

namespace fsae::car {
namespace {

using msg::CarMode;
using msg::Refusal;

bool in_range(float v, float lo, float hi) {
  return std::isfinite(v) && v >= lo && v <= hi;
}

bool at_rest_mode(CarMode m) {
  return m == CarMode::idle || m == CarMode::stopped;
}

}  // namespace

void ControlCycle::Impl::reply(std::int64_t now_ns, std::uint32_t seq, msg::Refusal r,
                               const char* text, CycleOutputs& out) noexcept {
  // At most one reply per drained command and one for a map: the ring holds 64 (asserted).
  if (out.reply_count >= out.replies.size()) return;
  msg::OperatorReply& rep = out.replies[out.reply_count++];
  rep = {};
  rep.version = msg::OperatorReply::kVersion;
  rep.seq = seq;
  rep.stamp_ns = now_ns;
  rep.refusal = static_cast<std::uint8_t>(r);
  rep.mode = static_cast<std::uint8_t>(mode);
  std::snprintf(rep.text, sizeof rep.text, "%s", text);
}

void ControlCycle::Impl::handle_commands(std::int64_t now_ns, const CycleInputs& in,
                                         CycleOutputs& out) noexcept {
  for (const msg::OperatorCommand& c : in.commands) handle(now_ns, c, out);
}

void ControlCycle::Impl::handle(std::int64_t now_ns, const msg::OperatorCommand& c,
                                CycleOutputs& out) noexcept {
  char text[msg::OperatorReply::kTextBytes];
  if (c.version != msg::OperatorCommand::kVersion) {
    std::snprintf(text, sizeof text, "command version %u, this car speaks version %u", c.version,
                  msg::OperatorCommand::kVersion);
    return reply(now_ns, c.seq, Refusal::bad_version, text, out);
  }
  using K = msg::OperatorCommandKind;
  if (c.kind == static_cast<std::uint8_t>(K::none) || c.kind >= msg::kOperatorCommandKindCount) {
    std::snprintf(text, sizeof text, "kind %u is not a command (1..%u)", unsigned{c.kind},
                  msg::kOperatorCommandKindCount - 1u);
    return reply(now_ns, c.seq, Refusal::bad_field, text, out);
  }
  switch (static_cast<K>(c.kind)) {
    case K::set_mode:
      return set_mode(now_ns, c, out);
    case K::load_map:
      if (c.map_slot > 1) {
        std::snprintf(text, sizeof text, "map_slot %u is not 0 or 1", c.map_slot);
        return reply(now_ns, c.seq, Refusal::bad_field, text, out);
      }
      if (!at_rest_mode(mode)) {
        std::snprintf(text, sizeof text, "maps load in idle or stopped, not in %s",
                      msg::to_string(mode));
        return reply(now_ns, c.seq, Refusal::not_in_this_mode, text, out);
      }
      if (load_pending || offer.load(std::memory_order_acquire) != offer_none) {
        return reply(now_ns, c.seq, Refusal::busy, "a map is being prepared; try again", out);
      }
      load_pending = true;
      load_seq = c.seq;
      out.map_request_slot = static_cast<int>(c.map_slot);
      out.map_request_generation = c.map_generation;
      return;  // answered when the map is offered (take_offered_map)
    case K::manual_drive:
      if (!in_range(c.steering, -1, 1)) {
        return reply(now_ns, c.seq, Refusal::bad_field, "steering not in [-1, 1]", out);
      }
      if (!in_range(c.throttle, 0, 1)) {
        return reply(now_ns, c.seq, Refusal::bad_field, "throttle not in [0, 1]", out);
      }
      if (!in_range(c.brake, 0, 1)) {
        return reply(now_ns, c.seq, Refusal::bad_field, "brake not in [0, 1]", out);
      }
      if (mode != CarMode::manual) {
        std::snprintf(text, sizeof text, "manual drive in manual mode only, not in %s",
                      msg::to_string(mode));
        return reply(now_ns, c.seq, Refusal::not_in_this_mode, text, out);
      }
      manual = c;
      have_manual = true;
      return reply(now_ns, c.seq, Refusal::accepted, "manual drive", out);
    case K::save_recording:
      if (mode != CarMode::record) {
        return reply(now_ns, c.seq, Refusal::nothing_recorded, "not recording", out);
      }
      mode = CarMode::idle;
      if (!end_recording(out)) {
        return reply(now_ns, c.seq, Refusal::nothing_recorded,
                     "recording had not started (no fresh estimate since record began)", out);
      }
      return reply(now_ns, c.seq, Refusal::accepted, "recording ended; map ready to save", out);
    case K::none:
      break;
  }
}

void ControlCycle::Impl::set_mode(std::int64_t now_ns, const msg::OperatorCommand& c,
                                  CycleOutputs& out) noexcept {
  char text[msg::OperatorReply::kTextBytes];
  if (c.mode >= msg::kCarModeCount) {
    std::snprintf(text, sizeof text, "mode %u is not a mode (0..%u)", unsigned{c.mode},
                  msg::kCarModeCount - 1u);
    return reply(now_ns, c.seq, Refusal::bad_field, text, out);
  }
  const auto want = static_cast<CarMode>(c.mode);
  if (want == CarMode::idle || want == CarMode::stopped) {
    if (mode == CarMode::record) (void)end_recording(out);
    mode = want;
    cycle_reasons = 0;  // the operator has seen the stop
    control::acknowledge_emergency(control_state);
    have_manual = false;
    std::snprintf(text, sizeof text, "%s", msg::to_string(want));
    return reply(now_ns, c.seq, Refusal::accepted, text, out);
  }
  if (want == mode) return reply(now_ns, c.seq, Refusal::accepted, "already in this mode", out);
  if (!at_rest_mode(mode)) {
    std::snprintf(text, sizeof text, "%s from idle or stopped only, not from %s",
                  msg::to_string(want), msg::to_string(mode));
    return reply(now_ns, c.seq, Refusal::not_in_this_mode, text, out);
  }
  const estimation::NavEstimate e = eskf.estimate(now_ns);
  if (want == CarMode::record) {
    if (held_seen) {
      return reply(now_ns, c.seq, Refusal::busy, "the last recording is not saved yet", out);
    }
    if (e.stale()) {
      return reply(now_ns, c.seq, Refusal::estimate_not_ready,
                   e.not_initialised ? "estimate not initialised" : "estimate stale", out);
    }
    mode = CarMode::record;
    recording_started = false;
    landmark_count = 0;
    return reply(now_ns, c.seq, Refusal::accepted, "recording", out);
  }
  if (want == CarMode::autonomous) {
    if (active.load(std::memory_order_relaxed) < 0) {
      return reply(now_ns, c.seq, Refusal::no_map, "no map loaded", out);
    }
    if (e.stale()) {
      return reply(now_ns, c.seq, Refusal::estimate_not_ready,
                   e.not_initialised ? "estimate not initialised" : "estimate stale", out);
    }
    if (degraded()) {
      return reply(now_ns, c.seq, Refusal::estimate_not_ready, "a device is stale or lost", out);
    }
    mode = CarMode::autonomous;
    // 0: one lap on a closed map (an open map ends at its last waypoint whatever the count).
    laps_target = std::max<std::uint16_t>(c.laps, 1);
    run_done = false;
    std::snprintf(text, sizeof text, "autonomous, %u lap(s)", unsigned{laps_target});
    return reply(now_ns, c.seq, Refusal::accepted, text, out);
  }
  // manual
  if (degraded()) {
    return reply(now_ns, c.seq, Refusal::estimate_not_ready, "a device is stale or lost", out);
  }
  mode = CarMode::manual;
  have_manual = false;
  manual_steering = gated_steering;
  manual_throttle = 0;
  return reply(now_ns, c.seq, Refusal::accepted, "manual", out);
}

void ControlCycle::Impl::manual_command(std::int64_t now_ns, double dt_s,
                                        control::ActuatorCommand& cmd) noexcept {
  const std::int64_t age_ns = now_ns - manual.sent_ns;
  const bool fresh = have_manual && age_ns <= manual_max_age_ns && -age_ns <= manual_max_age_ns;
  if (!fresh) {  // stale (or none yet): brake, hold the wheel
    manual_throttle = 0;
    cmd = {manual_steering, 0.0, control_config.hold_brake_fraction};
    return;
  }
  const double steer_step = cfg.limits.manual_steering_rate_per_s * dt_s;
  manual_steering = std::clamp(static_cast<double>(manual.steering), manual_steering - steer_step,
                               manual_steering + steer_step);
  // Throttle rises at the rate limit and falls at once; braking is never delayed.
  manual_throttle = std::min(static_cast<double>(manual.throttle),
                             manual_throttle + cfg.limits.manual_throttle_rate_per_s * dt_s);
  cmd = {manual_steering, manual.brake > 0 ? 0.0 : manual_throttle,
         static_cast<double>(manual.brake)};
  if (manual.brake > 0) manual_throttle = 0;
}

}  // namespace fsae::car
