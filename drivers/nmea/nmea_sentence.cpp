// Field-level decoding of the NMEA sentences (protocols.md §3.2-3.6, pitfalls §3.8).
#include <cmath>
#include <limits>

#include "drivers/nmea/nmea_fields.hpp"
#include "drivers/nmea/nmea_parser.hpp"

namespace fsae::drivers::nmea {
namespace {

using detail::parse_char;
using detail::parse_coordinate;
using detail::parse_date;
using detail::parse_decimal;
using detail::parse_time;
using detail::parse_uint;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMpsPerKnot = 1852.0 / 3600.0;  // 1 kn = 1 nautical mile (1852 m) per hour
constexpr double kMpsPerKmh = 1000.0 / 3600.0;

// Up to 40 fields: an 80-character sentence has at most 40 non-empty ones, and every decoded
// type has fewer than 25; a longer list marks the sentence as unknown-or-malformed.
struct Fields {
  static constexpr std::size_t kMax = 40;
  std::array<std::string_view, kMax> f{};
  std::size_t n = 0;
  bool overflow = false;
  [[nodiscard]] std::string_view operator[](std::size_t i) const noexcept {
    return i < n ? f[i] : std::string_view{};
  }
};

Fields split(std::string_view content) noexcept {
  Fields out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= content.size(); ++i) {
    if (i == content.size() || content[i] == ',') {
      if (out.n == Fields::kMax) {
        out.overflow = true;
        break;
      }
      out.f[out.n++] = content.substr(start, i - start);
      start = i + 1;
    }
  }
  return out;
}

// Throws nothing: a decoder step returns false naming the bad field in `bad`.
struct Cursor {
  const Fields& fields;
  std::uint8_t bad = 0;
  bool fail(std::size_t i) noexcept {
    bad = static_cast<std::uint8_t>(i);
    return false;
  }
  // Optional decimal: empty -> has=false, value untouched; bad syntax -> false.
  bool decimal(std::size_t i, bool& has, double& value, double lo, double hi) noexcept {
    const std::string_view s = fields[i];
    has = false;
    if (s.empty()) return true;
    if (!parse_decimal(s, value) || value < lo || value > hi) return fail(i);
    has = true;
    return true;
  }
  bool decimal_or_nan(std::size_t i, double& value, double lo, double hi) noexcept {
    bool has = false;
    value = kNaN;
    return decimal(i, has, value, lo, hi);
  }
  template <class T>
  bool uint(std::size_t i, T& value, std::size_t digits, std::uint32_t hi) noexcept {
    const std::string_view s = fields[i];
    if (s.empty()) return true;
    std::uint32_t v = 0;
    if (!parse_uint(s, v, digits) || v > hi) return fail(i);
    value = static_cast<T>(v);
    return true;
  }
  bool time(std::size_t i, bool& has, std::int64_t& ns) noexcept {
    has = false;
    if (fields[i].empty()) return true;
    if (!parse_time(fields[i], ns)) return fail(i);
    has = true;
    return true;
  }
  bool ch(std::size_t i, std::string_view allowed, char& out) noexcept {
    if (fields[i].empty()) return true;
    return parse_char(fields[i], allowed, out) || fail(i);
  }
  // lat, N/S, lon, E/W at i..i+3: all four empty, or all four valid.
  bool position(std::size_t i, bool& has, double& lat, double& lon) noexcept {
    has = false;
    const bool any = !fields[i].empty() || !fields[i + 1].empty() || !fields[i + 2].empty() ||
                     !fields[i + 3].empty();
    if (!any) return true;
    if (!parse_coordinate(fields[i], fields[i + 1], 2, lat)) return fail(i);
    if (!parse_coordinate(fields[i + 2], fields[i + 3], 3, lon)) return fail(i + 2);
    has = true;
    return true;
  }
  bool unit(std::size_t i, char letter) noexcept {
    return fields[i].empty() || (fields[i].size() == 1 && fields[i][0] == letter) || fail(i);
  }
};

constexpr std::string_view kFaaModes = "ADEFMNPRS";

Decoded malformed(const Cursor& c) noexcept {
  return ParseError{ErrorReason::malformed, 0, c.bad};
}

Decoded decode_gga(const Fields& f, Talker talker) noexcept {
  Cursor c{f};
  Gga m;
  m.talker = talker;
  m.hdop = kNaN;
  m.dgps_age_s = kNaN;
  std::uint16_t station = 0;
  bool has_station = !f[14].empty();
  if (f.n != 15) {  // 14 data fields, always present (§3.2); only their contents may be empty
    c.fail(f.n < 15 ? f.n : 15);
    return malformed(c);
  }
  const bool ok =
      c.time(1, m.has_time, m.time_of_day_ns) &&
      c.position(2, m.has_position, m.lat_deg, m.lon_deg) && c.uint(6, m.fix_quality, 1, 8) &&
      c.uint(7, m.num_sats, 2, 99) && c.decimal_or_nan(8, m.hdop, 0.0, 99.99) &&
      c.decimal(9, m.has_alt, m.alt_msl_m, -10000.0, 100000.0) && c.unit(10, 'M') &&
      c.decimal(11, m.has_geoid_sep, m.geoid_sep_m, -1000.0, 1000.0) && c.unit(12, 'M') &&
      c.decimal_or_nan(13, m.dgps_age_s, 0.0, 99999.0) && c.uint(14, station, 4, 1023);
  if (!ok) return malformed(c);
  if (has_station) m.dgps_station = static_cast<std::int16_t>(station);
  return m;
}

Decoded decode_rmc(const Fields& f, Talker talker) noexcept {
  Cursor c{f};
  Rmc m;
  m.talker = talker;
  // 11 data fields before NMEA 2.3, 12 with the FAA mode, 13 with 4.1's nav status (§3.3).
  if (f.n < 12 || f.n > 14) {
    c.fail(f.n < 12 ? f.n : 14);
    return malformed(c);
  }
  char status = '\0';
  char var_dir = '\0';
  bool ok = c.time(1, m.has_time, m.time_of_day_ns) && c.ch(2, "AV", status) &&
            c.position(3, m.has_position, m.lat_deg, m.lon_deg) &&
            c.decimal(7, m.has_speed, m.speed_mps, 0.0, 9999.0) &&
            c.decimal(8, m.has_track, m.track_deg, 0.0, 360.0) &&
            c.decimal(10, m.has_mag_var, m.mag_var_deg, 0.0, 180.0) && c.ch(11, "EW", var_dir) &&
            c.ch(12, kFaaModes, m.faa_mode) && c.ch(13, "ASCUV", m.nav_status);
  if (ok && !f[9].empty()) {
    ok = parse_date(f[9], m.date.year, m.date.month, m.date.day) || c.fail(9);
    m.has_date = ok;
  }
  if (ok && m.has_mag_var && var_dir == '\0') ok = c.fail(11);
  if (!ok) return malformed(c);
  // NMEA 2.3+ mode 'N' (not valid) overrides an 'A' status, as gpsd reads it.
  m.valid = status == 'A' && m.faa_mode != 'N';
  m.speed_mps *= kMpsPerKnot;
  if (var_dir == 'W') m.mag_var_deg = -m.mag_var_deg;
  return m;
}

Decoded decode_vtg(const Fields& f, Talker talker) noexcept {
  Cursor c{f};
  Vtg m;
  m.talker = talker;
  bool has_knots = false;
  bool has_kmh = false;
  double knots = 0;
  double kmh = 0;
  bool ok = false;
  // The old form has no unit letters; the new one (NMEA 3.01+, MTK) has T at field 2 (§3.4).
  if (f.n == 5 && f[2] != "T") {
    m.old_form = true;
    ok = c.decimal(1, m.has_track, m.track_deg, 0.0, 360.0) &&
         c.decimal(2, m.has_track_mag, m.track_mag_deg, 0.0, 360.0) &&
         c.decimal(3, has_knots, knots, 0.0, 9999.0) && c.decimal(4, has_kmh, kmh, 0.0, 99999.0);
  } else if (f.n == 9 || f.n == 10) {
    ok = c.decimal(1, m.has_track, m.track_deg, 0.0, 360.0) && c.unit(2, 'T') &&
         c.decimal(3, m.has_track_mag, m.track_mag_deg, 0.0, 360.0) && c.unit(4, 'M') &&
         c.decimal(5, has_knots, knots, 0.0, 9999.0) && c.unit(6, 'N') &&
         c.decimal(7, has_kmh, kmh, 0.0, 99999.0) && c.unit(8, 'K') &&
         c.ch(9, kFaaModes, m.faa_mode);
  } else {
    c.fail(f.n);
  }
  if (!ok) return malformed(c);
  m.has_speed = has_knots || has_kmh;
  m.speed_mps = has_knots ? knots * kMpsPerKnot : kmh * kMpsPerKmh;
  return m;
}

Decoded decode_gsa(const Fields& f, Talker talker) noexcept {
  Cursor c{f};
  Gsa m;
  m.talker = talker;
  // 17 data fields; NMEA 4.11 adds the system ID as an 18th (§3.5).
  if (f.n != 18 && f.n != 19) {
    c.fail(f.n);
    return malformed(c);
  }
  bool ok = c.ch(1, "AM", m.mode) && c.uint(2, m.fix_type, 1, 3);
  for (std::size_t i = 3; ok && i < 15; ++i) {
    if (f[i].empty()) continue;
    std::uint16_t prn = 0;
    ok = c.uint(i, prn, 3, 999);
    if (ok) m.prns[m.num_prns++] = prn;
  }
  ok = ok && c.decimal_or_nan(15, m.pdop, 0.0, 99.99) && c.decimal_or_nan(16, m.hdop, 0.0, 99.99) &&
       c.decimal_or_nan(17, m.vdop, 0.0, 99.99) && c.uint(18, m.system_id, 2, 15);
  if (ok && m.fix_type == 0 && !f[2].empty()) ok = c.fail(2);  // 0 is not a fix type
  if (!ok) return malformed(c);
  return m;
}

Decoded decode_gsv(const Fields& f, Talker talker) noexcept {
  Cursor c{f};
  Gsv m;
  m.talker = talker;
  // 3 header fields, then 0..4 blocks of 4; a last block may lack its SNR (3 fields), and NMEA
  // 4.10 appends a signal ID (one extra field).
  const std::size_t rest = f.n < 4 ? 0 : f.n - 4;
  const bool has_signal_id = rest % 4 == 1;
  const std::size_t block_fields = has_signal_id ? rest - 1 : rest;
  const std::size_t blocks = (block_fields + 3) / 4;
  if (f.n < 4 || blocks > 4 || block_fields % 4 == 2) {
    c.fail(f.n);
    return malformed(c);
  }
  if (f[1].empty() || f[2].empty() || f[3].empty()) {
    c.fail(f[1].empty() ? 1 : f[2].empty() ? 2 : 3);
    return malformed(c);
  }
  bool ok = c.uint(1, m.total_sentences, 1, 9) && c.uint(2, m.sentence_number, 1, 9) &&
            c.uint(3, m.sats_in_view, 2, 99);
  if (!ok) return malformed(c);
  if (m.total_sentences == 0 || m.sentence_number == 0 || m.sentence_number > m.total_sentences) {
    c.fail(2);
    return malformed(c);
  }
  for (std::size_t b = 0; ok && b < blocks; ++b) {
    const std::size_t i = 4 + 4 * b;
    if (f[i].empty() && f[i + 1].empty() && f[i + 2].empty() && f[i + 3].empty()) continue;
    GsvSatellite& s = m.satellites[m.num_satellites];
    double el = 0, az = 0, snr = 0;
    ok = !f[i].empty() && c.uint(i, s.prn, 3, 999) && c.decimal_or_nan(i + 1, el, -90.0, 90.0) &&
         c.decimal_or_nan(i + 2, az, 0.0, 360.0) &&
         (i + 3 >= 4 + block_fields || c.decimal_or_nan(i + 3, snr, 0.0, 99.9));
    if (i + 3 >= 4 + block_fields) snr = kNaN;
    if (!ok && c.bad == 0) c.fail(i);
    s.elevation_deg = static_cast<float>(el);
    s.azimuth_deg = static_cast<float>(az);
    s.snr_db = static_cast<float>(snr);
    if (ok) ++m.num_satellites;
  }
  if (ok && has_signal_id) ok = c.uint(f.n - 1, m.signal_id, 2, 15);
  // Truncation check: only the last sentence of a group may carry fewer than 4 satellites, and a
  // group cannot list more satellites than it says are in view.
  if (ok && m.sentence_number < m.total_sentences && m.num_satellites != 4) ok = c.fail(f.n - 1);
  if (ok && 4U * (m.sentence_number - 1U) + m.num_satellites > m.sats_in_view) ok = c.fail(3);
  if (!ok) return malformed(c);
  return m;
}

Decoded decode_gst(const Fields& f, Talker talker) noexcept {
  Cursor c{f};
  Gst m;
  m.talker = talker;
  if (f.n != 9) {
    c.fail(f.n);
    return malformed(c);
  }
  const bool ok =
      c.time(1, m.has_time, m.time_of_day_ns) && c.decimal_or_nan(2, m.rms_m, 0.0, 1e6) &&
      c.decimal_or_nan(3, m.sigma_major_m, 0.0, 1e6) &&
      c.decimal_or_nan(4, m.sigma_minor_m, 0.0, 1e6) &&
      c.decimal_or_nan(5, m.orientation_deg, 0.0, 360.0) &&
      c.decimal_or_nan(6, m.sigma_lat_m, 0.0, 1e6) &&
      c.decimal_or_nan(7, m.sigma_lon_m, 0.0, 1e6) && c.decimal_or_nan(8, m.sigma_alt_m, 0.0, 1e6);
  if (!ok) return malformed(c);
  return m;
}

Decoded decode_pmtk001(const Fields& f) noexcept {
  Cursor c{f};
  PmtkAck m;
  std::uint8_t flag = 0;
  // Some firmware appends fields after the flag; they are ignored.
  const bool ok = f.n >= 3 && !f[1].empty() && !f[2].empty() && c.uint(1, m.command, 3, 999) &&
                  c.uint(2, flag, 1, 3);
  if (!ok) {
    if (c.bad == 0) c.fail(f.n < 3 ? f.n : (f[1].empty() ? 1 : 2));
    return malformed(c);
  }
  m.flag = static_cast<AckFlag>(flag);
  return m;
}

bool is_address_char(char ch) noexcept {
  return (ch >= 'A' && ch <= 'Z') || detail::is_digit(ch);
}

}  // namespace

Decoded decode_sentence(std::string_view content) noexcept {
  const Fields f = split(content);
  const std::string_view address = f[0];
  for (const char ch : address) {
    if (!is_address_char(ch)) return ParseError{ErrorReason::malformed, 0, 0};
  }
  if (address.empty()) return ParseError{ErrorReason::malformed, 0, 0};
  if (f.overflow) return Unknown{};  // no decoded type has this many fields
  if (address == "PMTK001") return decode_pmtk001(f);
  if (address.size() != 5 || address[0] == 'P') return Unknown{};  // proprietary or odd
  const Talker talker{{address[0], address[1]}};
  const std::string_view type = address.substr(2);
  if (type == "GGA") return decode_gga(f, talker);
  if (type == "RMC") return decode_rmc(f, talker);
  if (type == "VTG") return decode_vtg(f, talker);
  if (type == "GSA") return decode_gsa(f, talker);
  if (type == "GSV") return decode_gsv(f, talker);
  if (type == "GST") return decode_gst(f, talker);
  return Unknown{};
}

}  // namespace fsae::drivers::nmea
