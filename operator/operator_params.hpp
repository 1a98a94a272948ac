#pragma once
// The [operator] parameters of fsae-operator (config/README.md: declared once).

#include <string>

#include "config/params.hpp"

namespace fsae::op {

struct OperatorParams {
  std::string listen;  // "HOST:PORT"
  std::string password_file;
  std::string map_dir;
  std::string run_dir_root;
  std::string web_root;
  double sse_rate_hz;
  int sse_queue_events;
  double sse_write_timeout_s;
  int max_body_bytes;
  double session_lifetime_s;
  int login_max_failures;
  double login_window_s;
  double command_timeout_s;
  std::string control_shm_name;
  std::string safety_shm_name;
  int http_threads;
  // The base station's joystick (operator/README.md "Joystick").
  std::string joystick_listen;  // "HOST:PORT", "" = off
  std::string joystick_key_file;
  double joystick_max_rate_hz;
  double joystick_session_switch_s;
};

const config::Section<OperatorParams>& operator_section();

struct ListenAddress {
  std::string host;
  int port = 0;  // 0 = any free port
};
// "127.0.0.1:8080" -> {127.0.0.1, 8080}; throws std::runtime_error naming operator.listen.
[[nodiscard]] ListenAddress parse_listen(const std::string& listen);

}  // namespace fsae::op
