#include "car/app/device_endpoints.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace fsae::car {

DeviceEndpoints endpoints_from_config(const drivers::LinkParams& links,
                                      const drivers::lowlevel::LowLevelParams& ll,
                                      const drivers::ibeo::IbeoParams& ibeo) {
  DeviceEndpoints e;
  e.gps_path = links.gps_path;
  e.gps_baud = links.gps_baud;
  e.imu_path = links.imu_path;
  e.imu_baud = links.imu_baud;
  e.lowlevel_path = ll.device;
  e.lowlevel_baud = ll.baud;
  e.lidar_host = ibeo.host;
  e.lidar_port = static_cast<std::uint16_t>(ibeo.port);
  return e;
}

DeviceEndpoints apply_devices_json(DeviceEndpoints base, std::string_view json_text,
                                   const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(json_text, nullptr, false);
  if (j.is_discarded()) throw std::invalid_argument(source + ": not valid JSON");
  if (!j.is_object()) throw std::invalid_argument(source + ": not a JSON object");
  const auto path = [&](const char* key) {
    const auto it = j.find(key);
    if (it == j.end()) throw std::invalid_argument(source + ": no \"" + std::string(key) + "\"");
    if (!it->is_string() || it->get<std::string>().empty()) {
      throw std::invalid_argument(source + ": \"" + std::string(key) +
                                  "\" must be a non-empty string (a device path)");
    }
    return it->get<std::string>();
  };
  base.gps_path = path("gps_tty");
  base.imu_path = path("imu_tty");
  base.lowlevel_path = path("lowlevel_tty");
  const auto port = j.find("lidar_port");
  if (port == j.end()) throw std::invalid_argument(source + ": no \"lidar_port\"");
  if (!port->is_number_integer() || port->get<std::int64_t>() < 1 ||
      port->get<std::int64_t>() > 65535) {
    throw std::invalid_argument(source + ": \"lidar_port\" must be an integer in 1..65535");
  }
  base.lidar_port = static_cast<std::uint16_t>(port->get<std::int64_t>());
  base.lidar_host = "127.0.0.1";  // fsae-sim serves the lidar on the same machine
  return base;
}

}  // namespace fsae::car
