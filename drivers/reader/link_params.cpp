#include "drivers/reader/link_params.hpp"

namespace fsae::drivers {

const config::Section<LinkParams>& link_section() {
  using P = LinkParams;
  static const config::Section<P> section{
      "drivers.links",
      {
          // Stable by-id links survive re-enumeration (serial_port.hpp); these are generic.
          config::text("gps_path", &P::gps_path, "/dev/ttyUSB0", {},
                       "Serial device of the MTK GPS (a /dev/serial/by-id/ link on the car)"),
          // The QStarz's USB-serial runs at 115200; a pty ignores the rate.
          config::integer("gps_baud", &P::gps_baud, "baud", 4800, 921600, 115200,
                          "Serial rate of the GPS link (8N1)"),
          // 200 ms = 5 Hz, what the original car set with PMTK220 (original-system.md).
          config::integer("gps_fix_interval_ms", &P::gps_fix_interval_ms, "ms", 100, 10000, 200,
                          "Fix interval asked of the GPS at start-up (PMTK220)"),
          config::real("gps_reply_timeout_s", &P::gps_reply_timeout_s, "s", 0.05, 10.0, 0.5,
                       "Wait for each $PMTK001 acknowledgement at start-up"),
          config::integer("gps_attempts", &P::gps_attempts, "", 1, 20, 3,
                          "Sends of each start-up command before the GPS is refused"),
          config::text("imu_path", &P::imu_path, "/dev/ttyUSB1", {},
                       "Serial device of the Xsens IMU (a /dev/serial/by-id/ link on the car)"),
          // The MTi's factory rate.
          config::integer("imu_baud", &P::imu_baud, "baud", 9600, 921600, 115200,
                          "Serial rate of the IMU link (8N1)"),
      }};
  return section;
}

}  // namespace fsae::drivers
