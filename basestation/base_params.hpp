#pragma once
// The [basestation] parameters of fsae-basestation.

#include <string>

#include "basestation/joystick_input.hpp"
#include "config/params.hpp"

namespace fsae::basestation {

struct BaseParams {
  std::string car_address;
  int car_port;
  std::string bind_address;
  int car_id;
  std::string key_file;
  double rate_hz;
  double confirm_timeout_s;
  double reset_pulse_s;
  std::string stop_line;
  int stop_repeats;
  // The joystick (issue 14, Drive): evdev device, its axes, and the signed drive datagrams.
  std::string joystick_device;
  std::string operator_address;
  std::string joystick_key_file;
  double joystick_rate_hz;
  double joystick_reopen_s;
  int joystick_steer_axis, joystick_steer_min, joystick_steer_max;
  bool joystick_steer_invert;
  int joystick_throttle_axis, joystick_throttle_min, joystick_throttle_max;
  bool joystick_throttle_invert;
  int joystick_brake_axis, joystick_brake_min, joystick_brake_max;
  bool joystick_brake_invert;
  double joystick_deadband;
  int joystick_deadman_button;
};

const config::Section<BaseParams>& base_section();

// The joystick's axes and button as the pure reader takes them; throws std::runtime_error
// naming the keys when an axis' minimum is not below its maximum.
[[nodiscard]] JoystickConfig joystick_config(const BaseParams& p);

}  // namespace fsae::basestation
