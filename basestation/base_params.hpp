#pragma once
// The [basestation] parameters of fsae-basestation.

#include <string>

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
};

const config::Section<BaseParams>& base_section();

}  // namespace fsae::basestation
