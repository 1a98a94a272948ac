#pragma once
// The [drivers.links] parameters: where the GPS and the IMU are plugged in and how the GPS is
// started. The low-level board's port is [drivers.lowlevel] device/baud and the IBEO's address
// [drivers.ibeo] host/port; fsae-control --devices FILE overrides all four from fsae-sim.

#include <string>

#include "config/params.hpp"

namespace fsae::drivers {

struct LinkParams {
  std::string gps_path;
  int gps_baud;
  int gps_fix_interval_ms;
  double gps_reply_timeout_s;
  int gps_attempts;
  std::string imu_path;
  int imu_baud;
};

const config::Section<LinkParams>& link_section();

}  // namespace fsae::drivers
