#pragma once
// Start-up configuration of an Xsens MTi over its link: runs the XsensConfigurator (wake-up,
// GoToConfig, output mode/settings/period or SetOutputConfiguration, GoToMeasurement), writing
// what it asks for and feeding it every reply, until it is done or has failed. On success the
// parser is told the legacy layout the device now sends. Blocking: the IMU reader thread runs it
// once before it streams (and again after a WakeUp, which means the device rebooted).

#include <cstdint>
#include <optional>
#include <string>

#include "drivers/transport/stream_link.hpp"
#include "drivers/xsens/xsens_configurator.hpp"
#include "drivers/xsens/xsens_parser.hpp"

namespace fsae::drivers {

struct XsensConfigureResult {
  bool ok = false;
  std::string error;  // e.g. "imu: no reply to SetOutputSettings within 0.5 s (2 attempts)"
  std::optional<std::uint32_t> device_id;
};

// `configurator` must have been made with the link's name as its device name.
XsensConfigureResult configure_xsens_blocking(StreamLink& link, xsens::XsensParser& parser,
                                              xsens::XsensConfigurator& configurator,
                                              const xsens::XsensDeviceSetup& setup);

}  // namespace fsae::drivers
