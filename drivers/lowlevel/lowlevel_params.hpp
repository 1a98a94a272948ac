#pragma once
// The [drivers.lowlevel] parameters: the Arduino low-level link.

#include <cstdint>
#include <string>

#include "config/params.hpp"
#include "drivers/lowlevel/lowlevel_monitor.hpp"

namespace fsae::drivers::lowlevel {

struct LowLevelParams {
  std::string protocol;
  std::string device;
  int baud;
  double command_period_s;
  double ack_timeout_s;
};

// Declared once; the defaults come from here.
const config::Section<LowLevelParams>& lowlevel_section();

[[nodiscard]] LinkMonitorConfig to_monitor_config(const LowLevelParams& params);

}  // namespace fsae::drivers::lowlevel
