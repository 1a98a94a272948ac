#include "basestation/joystick_input.hpp"

#include <linux/input.h>

#include <algorithm>
#include <cstring>

namespace fsae::basestation {

static_assert(sizeof(input_event) == EventParser::kRecordBytes,
              "input_event is 24 bytes on the 64-bit targets we build for");

namespace {

double apply_deadband(double t, double deadband) noexcept {
  if (t < deadband) return 0;
  return (t - deadband) / (1.0 - deadband);  // rescaled: full deflection still reads 1
}

double unit_position(int raw, const AxisConfig& a) noexcept {
  const double span = static_cast<double>(a.max_raw) - a.min_raw;
  return std::clamp((static_cast<double>(raw) - a.min_raw) / span, 0.0, 1.0);
}

}  // namespace

double normalise_centred(int raw, const AxisConfig& a) noexcept {
  if (a.min_raw >= a.max_raw) return 0;
  double t = 2.0 * unit_position(raw, a) - 1.0;
  if (a.invert) t = -t;
  const double mag = apply_deadband(t < 0 ? -t : t, a.deadband);
  return t < 0 ? -mag : mag;
}

double normalise_pedal(int raw, const AxisConfig& a) noexcept {
  if (a.min_raw >= a.max_raw) return 0;
  double t = unit_position(raw, a);
  if (a.invert) t = 1.0 - t;
  return apply_deadband(t, a.deadband);
}

JoystickState resting_state(const JoystickConfig& c) noexcept {
  JoystickState s;
  const auto rest = [](const AxisConfig& a) { return a.invert ? a.max_raw : a.min_raw; };
  // Integer midpoint without overflow for ranges like -32768..32767.
  s.steering_raw =
      static_cast<int>((static_cast<long long>(c.steering.min_raw) + c.steering.max_raw) / 2);
  s.throttle_raw = rest(c.throttle);
  s.brake_raw = rest(c.brake);
  return s;
}

bool apply(JoystickState& s, const InputEvent& e, const JoystickConfig& c) noexcept {
  ++s.events;
  if (e.type == EV_SYN && e.code == SYN_DROPPED) {
    ++s.syn_dropped;
    return false;
  }
  if (e.type == EV_ABS) {
    // One code may drive several axes (a test rig, an odd mapping): each takes it.
    bool changed = false;
    for (const auto& [axis, raw] :
         {std::pair{&c.steering, &s.steering_raw}, std::pair{&c.throttle, &s.throttle_raw},
          std::pair{&c.brake, &s.brake_raw}}) {
      if (e.code == axis->code) {
        *raw = e.value;
        changed = true;
      }
    }
    return changed;
  }
  if (e.type == EV_KEY && c.deadman_button != 0 && e.code == c.deadman_button) {
    s.deadman_down = e.value != 0;  // 1 press, 2 autorepeat, 0 release
    return true;
  }
  return false;
}

StickOutput output(const JoystickState& s, const JoystickConfig& c) noexcept {
  StickOutput o;
  o.steering = normalise_centred(s.steering_raw, c.steering);
  o.throttle = normalise_pedal(s.throttle_raw, c.throttle);
  o.brake = normalise_pedal(s.brake_raw, c.brake);
  o.deadman_held = c.deadman_button == 0 || s.deadman_down;
  return o;
}

InputEvent EventParser::parse(const std::uint8_t* record) noexcept {
  input_event raw{};
  std::memcpy(&raw, record, sizeof raw);
  return {raw.type, raw.code, raw.value};
}

}  // namespace fsae::basestation
