#pragma once
// The [watchdog] parameters of the fsae-watchdog process: loop, link, segment and line names.

#include <cstdint>
#include <string>

#include "config/params.hpp"

namespace fsae::safety {

struct WatchdogParams {
  double rate_hz;
  int fifo_priority;
  int cpu;
  bool lock_memory;
  bool require_rt;
  std::string bind_address;
  int port;
  int car_id;
  std::string key_file;
  double link_max_age_s;
  int max_datagrams_per_cycle;
  std::string shm_name;
  std::string default_mode;
  std::string trip_relay_line;
  std::string brake_line;
  std::string alarm_line;
  std::string alive_line;
  std::string arm_line;
  std::string throttle_line;
  std::string estop_line;
  std::string drive_power_sense_line;
  std::string brake_sense_line;
};

const config::Section<WatchdogParams>& watchdog_section();

}  // namespace fsae::safety
