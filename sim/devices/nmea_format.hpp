#pragma once
// Text formatting shared by the NMEA emulator: coordinates, UTC, checksummed sentences.
// Device-side encoders; the drivers have only the host-side builders (pmtk.hpp).

#include <cstdint>
#include <string>
#include <string_view>

namespace fsae::sim::nmea_format {

// "3158.8632,S" / "11549.0684,E": degrees and minutes with `decimals` decimals of minutes,
// rounded once so a carry into the degrees is exact.
std::string latitude(double lat_deg, int decimals);
std::string longitude(double lon_deg, int decimals);

struct UtcFields {
  std::string time;  // hhmmss.sss
  std::string date;  // ddmmyy
};
// unix_ns: nanoseconds since 1970-01-01 UTC (leap seconds ignored, as NMEA time does).
UtcFields utc(std::int64_t unix_ns);

// Appends "$<body>*HH\r\n" to out.
void append_sentence(std::string& out, std::string_view body);

}  // namespace fsae::sim::nmea_format
