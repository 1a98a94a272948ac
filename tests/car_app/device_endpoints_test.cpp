// devices.json from fsae-sim over the config's endpoints: every key used, every malformed one
// named.
#include "car/app/device_endpoints.hpp"

#include <gtest/gtest.h>

namespace fsae::car {
namespace {

DeviceEndpoints config_endpoints() {
  return endpoints_from_config(drivers::link_section().defaults(),
                               drivers::lowlevel::lowlevel_section().defaults(),
                               drivers::ibeo::ibeo_section().defaults());
}

std::string error_of(std::string_view text) {
  try {
    (void)apply_devices_json(config_endpoints(), text, "run/devices.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DeviceEndpoints, ConfigDefaultsNameTheCarsPorts) {
  const DeviceEndpoints e = config_endpoints();
  EXPECT_EQ(e.lowlevel_path, "/dev/ttyACM0");
  EXPECT_EQ(e.lidar_port, 12002);
  EXPECT_EQ(e.lidar_host, "192.168.0.1");
  EXPECT_FALSE(e.gps_path.empty());
  EXPECT_FALSE(e.imu_path.empty());
}

TEST(DeviceEndpoints, TheSimulatorsFileReplacesPathsAndPortKeepingRates) {
  const DeviceEndpoints e = apply_devices_json(config_endpoints(), R"({
    "gps_tty": "/dev/pts/7", "imu_tty": "/dev/pts/8", "lowlevel_tty": "/dev/pts/9",
    "lidar_port": 41234, "gpio_shm": "/fsae_gpio", "scenario": "paper-loop"})",
                                               "run/devices.json");
  EXPECT_EQ(e.gps_path, "/dev/pts/7");
  EXPECT_EQ(e.imu_path, "/dev/pts/8");
  EXPECT_EQ(e.lowlevel_path, "/dev/pts/9");
  EXPECT_EQ(e.lidar_port, 41234);
  EXPECT_EQ(e.lidar_host, "127.0.0.1");
  EXPECT_EQ(e.gps_baud, config_endpoints().gps_baud);
}

TEST(DeviceEndpoints, EveryMalformedFileIsRefusedNamingTheFileAndKey) {
  EXPECT_EQ(error_of("{"), "run/devices.json: not valid JSON");
  EXPECT_EQ(error_of("[1]"), "run/devices.json: not a JSON object");
  EXPECT_EQ(error_of(R"({"imu_tty":"/a","lowlevel_tty":"/b","lidar_port":1})"),
            "run/devices.json: no \"gps_tty\"");
  EXPECT_EQ(error_of(R"({"gps_tty":"","imu_tty":"/a","lowlevel_tty":"/b","lidar_port":1})"),
            "run/devices.json: \"gps_tty\" must be a non-empty string (a device path)");
  EXPECT_EQ(error_of(R"({"gps_tty":"/g","imu_tty":7,"lowlevel_tty":"/b","lidar_port":1})"),
            "run/devices.json: \"imu_tty\" must be a non-empty string (a device path)");
  EXPECT_EQ(error_of(R"({"gps_tty":"/g","imu_tty":"/i","lidar_port":1})"),
            "run/devices.json: no \"lowlevel_tty\"");
  EXPECT_EQ(error_of(R"({"gps_tty":"/g","imu_tty":"/i","lowlevel_tty":"/l"})"),
            "run/devices.json: no \"lidar_port\"");
  // The port's boundaries: 0 and 65536 out, 1 and 65535 in; a string or a fraction out.
  const auto with_port = [](const std::string& port) {
    return R"({"gps_tty":"/g","imu_tty":"/i","lowlevel_tty":"/l","lidar_port":)" + port + "}";
  };
  const std::string port_error = "run/devices.json: \"lidar_port\" must be an integer in 1..65535";
  EXPECT_EQ(error_of(with_port("0")), port_error);
  EXPECT_EQ(error_of(with_port("65536")), port_error);
  EXPECT_EQ(error_of(with_port("\"12002\"")), port_error);
  EXPECT_EQ(error_of(with_port("1.5")), port_error);
  EXPECT_EQ(error_of(with_port("1")), "");
  EXPECT_EQ(error_of(with_port("65535")), "");
}

}  // namespace
}  // namespace fsae::car
