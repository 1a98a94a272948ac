#pragma once
// Serial ports in raw mode (termios: 8N1, no flow control, no line discipline), opened through
// whatever path config gives, typically a stable /dev/serial/by-id/ link, which is resolved at
// every open so a USB adapter that re-enumerates under a new ttyUSBn is found again.

#include <string>

namespace fsae::drivers {

struct SerialSettings {
  std::string path;  // e.g. /dev/serial/by-id/usb-MTK_GPS_Receiver-if01
  int baud = 115200;
  bool exclusive = true;  // TIOCEXCL: a second opener (say gpsd) gets EBUSY instead of our bytes
};

// True when `baud` is one termios can set on Linux (50 ... 4000000).
[[nodiscard]] bool is_supported_baud(int baud);

// Opens and configures the port; returns a non-blocking fd, or -1 with `error` naming the path
// (and the device it resolved to) and the failing step. Blocking: start-up and reader threads.
int open_serial_port(const SerialSettings& settings, std::string& error);

}  // namespace fsae::drivers
