#pragma once
// Where fsae-control finds its four devices: from config ([drivers.links], [drivers.lowlevel],
// [drivers.ibeo]) or from the devices.json fsae-sim writes into its run directory (gps_tty,
// imu_tty, lowlevel_tty, lidar_port; the lidar on 127.0.0.1). Pure: the caller reads the file.

#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/ibeo/ibeo_params.hpp"
#include "drivers/lowlevel/lowlevel_params.hpp"
#include "drivers/reader/link_params.hpp"

namespace fsae::car {

struct DeviceEndpoints {
  std::string gps_path;
  int gps_baud = 0;
  std::string imu_path;
  int imu_baud = 0;
  std::string lowlevel_path;
  int lowlevel_baud = 0;
  std::string lidar_host;
  std::uint16_t lidar_port = 0;
};

[[nodiscard]] DeviceEndpoints endpoints_from_config(const drivers::LinkParams& links,
                                                    const drivers::lowlevel::LowLevelParams& ll,
                                                    const drivers::ibeo::IbeoParams& ibeo);

// `base` with the simulator's paths and port. Throws std::invalid_argument naming `source`
// and the key: not JSON, not an object, a key missing, a path not a non-empty string, a port
// not an integer in 1..65535. Keys fsae-sim writes for others (gpio_shm, truth_csv...) are
// ignored.
[[nodiscard]] DeviceEndpoints apply_devices_json(DeviceEndpoints base, std::string_view json_text,
                                                 const std::string& source);

}  // namespace fsae::car
