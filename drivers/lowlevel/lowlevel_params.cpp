#include "drivers/lowlevel/lowlevel_params.hpp"

#include <cmath>

namespace fsae::drivers::lowlevel {

const config::Section<LowLevelParams>& lowlevel_section() {
  using P = LowLevelParams;
  static const config::Section<P> section{
      "drivers.lowlevel",
      {
          // One protocol today; the key exists so another board can be added without
          // changing every config file.
          config::text("protocol", &P::protocol, "arduino-ascii", {"arduino-ascii"},
                       "Wire protocol of the low-level controller (original-system.md 2.4)"),
          // The original car's by-id path named one board's serial number; ours is generic.
          config::text("device", &P::device, "/dev/ttyACM0", {},
                       "Serial device of the low-level controller"),
          // Serial.begin(115200, SERIAL_8N1) in Low_Level_Code.ino.
          config::integer("baud", &P::baud, "baud", 9600, 1000000, 115200,
                          "Serial rate of the low-level link (8N1)"),
          // The original host sent every 50 ms; the firmware brakes after 300-500 ms without a
          // command, so the upper bound keeps at least two frames inside that window.
          config::real("command_period_s", &P::command_period_s, "s", 0.005, 0.15, 0.05,
                       "Period of the steering/drive command frames"),
          // The original host tripped after more than 0.3 s without an ACK.
          config::real("ack_timeout_s", &P::ack_timeout_s, "s", 0.05, 5.0, 0.3,
                       "Longest time without an ACK before the link counts as lost"),
      }};
  return section;
}

LinkMonitorConfig to_monitor_config(const LowLevelParams& params) {
  LinkMonitorConfig c;
  c.ack_timeout_ns = std::llround(params.ack_timeout_s * 1e9);
  return c;
}

}  // namespace fsae::drivers::lowlevel
