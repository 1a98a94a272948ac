#include "basestation/base_params.hpp"

#include <linux/input.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace fsae::basestation {

const config::Section<BaseParams>& base_section() {
  using P = BaseParams;
  static const config::Section<P> section{
      "basestation",
      {
          // The original car's address on the base-station network (original-system.md §2.6).
          config::text("car_address", &P::car_address, "192.168.2.1", {},
                       "IPv4 address of the car's watchdog"),
          config::integer("car_port", &P::car_port, "", 1, 65535, 47100,
                          "UDP port of the car's watchdog (watchdog.port)"),
          config::text("bind_address", &P::bind_address, "0.0.0.0", {},
                       "Local IPv4 address for the heartbeat socket"),
          config::integer("car_id", &P::car_id, "", 1, 2147483647, 1,
                          "Id of the car to supervise (watchdog.car_id)"),
          config::text("key_file", &P::key_file, "/etc/fsae/heartbeat.key", {},
                       "Pre-shared 32-byte heartbeat key (mode 0600)"),
          // Issue 5: 20 Hz; the car trips safety.base_timeout_s (200 ms, 4 periods) after the last
          // one.
          config::real("rate_hz", &P::rate_hz, "Hz", 1.0, 200.0, 20.0,
                       "Heartbeat rate (STOP datagrams repeat at the same rate)"),
          config::real("confirm_timeout_s", &P::confirm_timeout_s, "s", 0.5, 10.0, 3.0,
                       "Time allowed between a command letter and its 'y'"),
          // Long enough for several heartbeats to carry it, so one lost datagram does not
          // swallow the edge the car needs.
          config::real("reset_pulse_s", &P::reset_pulse_s, "s", 0.1, 5.0, 0.5,
                       "How long the reset flag is sent after 'R y'"),
          config::text("stop_line", &P::stop_line, "", {},
                       "[drivers.gpio] input line of a stop button (empty: no button)"),
          config::integer("stop_repeats", &P::stop_repeats, "", 1, 1000, 10,
                          "`fsae-basestation stop`: STOP datagrams sent, one per period"),
          config::text(
              "joystick_device", &P::joystick_device, "", {},
              "evdev device of the driving joystick, e.g. /dev/input/by-id/*-event-joystick"
              " (empty: none)"),
          // The car PC, where fsae-operator listens (operator.joystick_listen).
          config::text("operator_address", &P::operator_address, "192.168.2.1:47210", {},
                       "HOST:PORT of fsae-operator's joystick port"),
          // Not the heartbeat key: fsae-operator reads this one, and must not be able to forge
          // heartbeats (GO) if it is compromised.
          config::text("joystick_key_file", &P::joystick_key_file, "/etc/fsae/joystick.key", {},
                       "Pre-shared 32-byte key of the drive datagrams (mode 0600)"),
          // Issue 14: the console's own manual drive rate; control's manual staleness (0.25 s)
          // is 5 periods.
          config::real("joystick_rate_hz", &P::joystick_rate_hz, "Hz", 1.0, 100.0, 20.0,
                       "Drive datagram rate while the joystick is open"),
          config::real("joystick_reopen_s", &P::joystick_reopen_s, "s", 0.1, 60.0, 1.0,
                       "How often a missing or lost joystick is opened again"),
          // Defaults: an xpad gamepad (left stick X, right trigger ABS_RZ, left trigger ABS_Z).
          config::integer("joystick_steer_axis", &P::joystick_steer_axis, "", 0, ABS_MAX, ABS_X,
                          "ABS_* code of the steering axis"),
          config::integer("joystick_steer_min", &P::joystick_steer_min, "raw", -2147483647,
                          2147483647, -32768,
                          "Steering raw minimum when EVIOCGABS is not answered"),
          config::integer("joystick_steer_max", &P::joystick_steer_max, "raw", -2147483647,
                          2147483647, 32767, "Steering raw maximum when EVIOCGABS is not answered"),
          config::flag("joystick_steer_invert", &P::joystick_steer_invert, false,
                       "Steering: raw minimum is full right"),
          config::integer("joystick_throttle_axis", &P::joystick_throttle_axis, "", 0, ABS_MAX,
                          ABS_RZ, "ABS_* code of the throttle axis"),
          config::integer("joystick_throttle_min", &P::joystick_throttle_min, "raw", -2147483647,
                          2147483647, 0, "Throttle raw minimum when EVIOCGABS is not answered"),
          config::integer("joystick_throttle_max", &P::joystick_throttle_max, "raw", -2147483647,
                          2147483647, 1023, "Throttle raw maximum when EVIOCGABS is not answered"),
          config::flag("joystick_throttle_invert", &P::joystick_throttle_invert, false,
                       "Throttle: rests at its raw maximum (many wheel pedals)"),
          config::integer("joystick_brake_axis", &P::joystick_brake_axis, "", 0, ABS_MAX, ABS_Z,
                          "ABS_* code of the brake axis"),
          config::integer("joystick_brake_min", &P::joystick_brake_min, "raw", -2147483647,
                          2147483647, 0, "Brake raw minimum when EVIOCGABS is not answered"),
          config::integer("joystick_brake_max", &P::joystick_brake_max, "raw", -2147483647,
                          2147483647, 1023, "Brake raw maximum when EVIOCGABS is not answered"),
          config::flag("joystick_brake_invert", &P::joystick_brake_invert, false,
                       "Brake: rests at its raw maximum"),
          // A worn stick rests a few percent off centre; 5 % keeps that from steering.
          config::real("joystick_deadband", &P::joystick_deadband, "", 0.0, 0.5, 0.05,
                       "Share of each axis' travel read as rest"),
          config::integer("joystick_deadman_button", &P::joystick_deadman_button, "", 0, KEY_MAX, 0,
                          "EV_KEY code that must be held to drive (0: none); else brake"),
      }};
  return section;
}

JoystickConfig joystick_config(const BaseParams& p) {
  JoystickConfig c;
  c.steering = {p.joystick_steer_axis, p.joystick_steer_min, p.joystick_steer_max,
                p.joystick_steer_invert, p.joystick_deadband};
  c.throttle = {p.joystick_throttle_axis, p.joystick_throttle_min, p.joystick_throttle_max,
                p.joystick_throttle_invert, p.joystick_deadband};
  c.brake = {p.joystick_brake_axis, p.joystick_brake_min, p.joystick_brake_max,
             p.joystick_brake_invert, p.joystick_deadband};
  c.deadman_button = p.joystick_deadman_button;
  for (const auto& [name, a] : {std::pair{"steer", &c.steering}, std::pair{"throttle", &c.throttle},
                                std::pair{"brake", &c.brake}}) {
    if (a->min_raw >= a->max_raw) {
      throw std::runtime_error("basestation.joystick_" + std::string(name) + "_min (" +
                               std::to_string(a->min_raw) + ") must be below joystick_" + name +
                               "_max (" + std::to_string(a->max_raw) + ")");
    }
  }
  return c;
}

}  // namespace fsae::basestation
