#pragma once
// Field syntax checks for NMEA sentences (internal to drivers/nmea). Every parser returns false
// on a syntax or range violation, so a truncated sentence that still passes the weak XOR
// checksum is rejected (protocols.md §3.8, NeoGPS PR #38). Empty fields are handled by callers.

#include <array>
#include <cstdint>
#include <string_view>

namespace fsae::drivers::nmea::detail {

inline bool is_digit(char c) noexcept {
  return c >= '0' && c <= '9';
}

// Unsigned integer, 1..max_digits digits, no sign.
inline bool parse_uint(std::string_view s, std::uint32_t& out, std::size_t max_digits) noexcept {
  if (s.empty() || s.size() > max_digits) return false;
  std::uint32_t v = 0;
  for (const char c : s) {
    if (!is_digit(c)) return false;
    v = v * 10 + static_cast<std::uint32_t>(c - '0');
  }
  out = v;
  return true;
}

// [-]digits[.digits] or [-].digits: variable decimals, at most 15 significant digits so the
// mantissa is exact and value = mantissa / 10^k is correctly rounded (same double as strtod).
inline bool parse_decimal(std::string_view s, double& out) noexcept {
  static constexpr std::array<double, 16> kPow10{1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  bool negative = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  std::uint64_t mantissa = 0;
  std::size_t digits = 0;
  std::size_t decimals = 0;
  bool point = false;
  for (const char c : s) {
    if (c == '.') {
      if (point) return false;
      point = true;
    } else if (is_digit(c)) {
      if (++digits > 15) return false;
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      if (point) ++decimals;
    } else {
      return false;
    }
  }
  if (digits == 0 || s.back() == '.') return false;  // "5." is a cut-off "5.xx"
  const double v = static_cast<double>(mantissa) / kPow10[decimals];
  out = negative ? -v : v;
  return true;
}

// hhmmss[.f+] (MTK: hhmmss.sss; others 0..3 decimals; up to 9 kept). ss may be 60 (leap).
inline bool parse_time(std::string_view s, std::int64_t& time_of_day_ns) noexcept {
  if (s.size() < 6) return false;
  std::uint32_t hh = 0, mm = 0, ss = 0;
  if (!parse_uint(s.substr(0, 2), hh, 2) || !parse_uint(s.substr(2, 2), mm, 2) ||
      !parse_uint(s.substr(4, 2), ss, 2) || hh > 23 || mm > 59 || ss > 60) {
    return false;
  }
  std::int64_t ns = 0;
  if (s.size() > 6) {
    if (s[6] != '.' || s.size() == 7 || s.size() > 16) return false;
    std::int64_t scale = 100'000'000;
    for (const char c : s.substr(7)) {
      if (!is_digit(c)) return false;
      ns += (c - '0') * scale;
      scale /= 10;
    }
  }
  time_of_day_ns = ((hh * 3600LL + mm * 60LL + ss) * 1'000'000'000LL) + ns;
  return true;
}

// ddmmyy, day checked against the month (leap years by the Gregorian rule).
inline bool parse_date(std::string_view s, std::uint16_t& year, std::uint8_t& month,
                       std::uint8_t& day) noexcept {
  std::uint32_t dd = 0, mo = 0, yy = 0;
  if (s.size() != 6 || !parse_uint(s.substr(0, 2), dd, 2) || !parse_uint(s.substr(2, 2), mo, 2) ||
      !parse_uint(s.substr(4, 2), yy, 2) || mo < 1 || mo > 12 || dd < 1) {
    return false;
  }
  const std::uint32_t y = yy < 80 ? 2000 + yy : 1900 + yy;
  static constexpr std::array<std::uint32_t, 12> kDays{31, 28, 31, 30, 31, 30,
                                                       31, 31, 30, 31, 30, 31};
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  const std::uint32_t max_day = kDays[mo - 1] + (mo == 2 && leap ? 1U : 0U);
  if (dd > max_day) return false;
  year = static_cast<std::uint16_t>(y);
  month = static_cast<std::uint8_t>(mo);
  day = static_cast<std::uint8_t>(dd);
  return true;
}

// ddmm.mmmm (lat, deg_digits 2) or dddmm.mmmm (lon, 3) plus hemisphere: exact degree and minute
// widths, any number of minute decimals, minutes < 60, |result| <= 90 / 180.
inline bool parse_coordinate(std::string_view text, std::string_view hemisphere,
                             std::size_t deg_digits, double& out_deg) noexcept {
  const std::size_t point = text.find('.');
  const std::size_t int_len = point == std::string_view::npos ? text.size() : point;
  if (int_len != deg_digits + 2 || hemisphere.size() != 1) return false;
  if (point != std::string_view::npos && point + 1 == text.size()) return false;
  std::uint32_t deg = 0;
  double minutes = 0;
  if (!parse_uint(text.substr(0, deg_digits), deg, deg_digits) || !is_digit(text[deg_digits]) ||
      !parse_decimal(text.substr(deg_digits), minutes) || minutes >= 60.0) {
    return false;
  }
  const double limit = deg_digits == 2 ? 90.0 : 180.0;
  const double value = deg + minutes / 60.0;
  if (value > limit) return false;
  const char h = hemisphere[0];
  const char positive = deg_digits == 2 ? 'N' : 'E';
  const char negative = deg_digits == 2 ? 'S' : 'W';
  if (h != positive && h != negative) return false;
  out_deg = h == negative ? -value : value;
  return true;
}

// One of `allowed` (a single character), e.g. the status or unit letters.
inline bool parse_char(std::string_view s, std::string_view allowed, char& out) noexcept {
  if (s.size() != 1 || allowed.find(s[0]) == std::string_view::npos) return false;
  out = s[0];
  return true;
}

}  // namespace fsae::drivers::nmea::detail
