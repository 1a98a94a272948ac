#include "sim/devices/nmea_format.hpp"

#include <cmath>
#include <cstdio>

#include "drivers/nmea/nmea_parser.hpp"

namespace fsae::sim::nmea_format {
namespace {

std::string coordinate(double deg, int decimals, int degree_digits, char pos, char neg) {
  std::int64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const std::int64_t total = std::llround(std::abs(deg) * 60.0 * static_cast<double>(scale));
  const std::int64_t per_degree = 60 * scale;
  char buf[48];
  std::snprintf(buf, sizeof buf, "%0*lld%02lld.%0*lld,%c", degree_digits,
                static_cast<long long>(total / per_degree),
                static_cast<long long>(total % per_degree / scale), decimals,
                static_cast<long long>(total % scale), deg < 0 ? neg : pos);
  return buf;
}

// Days since 1970-01-01 to a civil date (the proleptic Gregorian algorithm by era).
void civil_from_days(std::int64_t z, int& y, int& m, int& d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const std::int64_t doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const std::int64_t doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const std::int64_t mp = (5 * doy + 2) / 153;
  d = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  m = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  y = static_cast<int>(yoe + era * 400 + (m <= 2 ? 1 : 0));
}

}  // namespace

std::string latitude(double lat_deg, int decimals) {
  return coordinate(lat_deg, decimals, 2, 'N', 'S');
}
std::string longitude(double lon_deg, int decimals) {
  return coordinate(lon_deg, decimals, 3, 'E', 'W');
}

UtcFields utc(std::int64_t unix_ns) {
  constexpr std::int64_t kDayNs = 86'400'000'000'000;
  std::int64_t days = unix_ns / kDayNs;
  std::int64_t rem = unix_ns % kDayNs;
  if (rem < 0) {
    rem += kDayNs;
    --days;
  }
  const std::int64_t ms = rem / 1'000'000;
  int y = 0, m = 0, d = 0;
  civil_from_days(days, y, m, d);
  char t[16], dt[16];
  std::snprintf(t, sizeof t, "%02d%02d%02d.%03d", static_cast<int>(ms / 3'600'000),
                static_cast<int>(ms / 60'000 % 60), static_cast<int>(ms / 1000 % 60),
                static_cast<int>(ms % 1000));
  std::snprintf(dt, sizeof dt, "%02d%02d%02d", d % 100, m % 100, y % 100);
  return {t, dt};
}

void append_sentence(std::string& out, std::string_view body) {
  char tail[8];
  std::snprintf(tail, sizeof tail, "*%02X\r\n", drivers::nmea::xor_checksum(body));
  out += '$';
  out += body;
  out += tail;
}

}  // namespace fsae::sim::nmea_format
