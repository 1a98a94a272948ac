#pragma once
// NMEA 0183 and MTK messages (protocols.md §3). Trivially copyable so they travel in SpscRings.
// Conventions: an empty field leaves its has_* flag false (kinematic fields) or its value NaN
// (quality figures: DOPs, sigmas, elevation/azimuth/SNR); rx_time_ns is set by the reader.

#include <array>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <variant>

namespace fsae::drivers::nmea {

// Two-character talker ("GP", "GN", ...) kept as received; proprietary sentences have "P\0".
struct Talker {
  std::array<char, 2> id{};
  [[nodiscard]] std::string_view view() const noexcept {
    return {id.data(), id[1] == '\0' ? std::size_t{1} : std::size_t{2}};
  }
};

struct Date {
  std::uint16_t year = 0;  // ddmmyy: yy < 80 -> 20yy, else 19yy (GPS time starts in 1980)
  std::uint8_t month = 0;  // 1..12
  std::uint8_t day = 0;    // 1..31, checked against the month
};

struct Gga {
  std::int64_t rx_time_ns = 0;
  Talker talker;
  bool has_time = false;
  std::int64_t time_of_day_ns = 0;  // since 00:00:00 UTC
  bool has_position = false;
  double lat_deg = 0;            // + north
  double lon_deg = 0;            // + east
  std::uint8_t fix_quality = 0;  // 0 invalid .. 8 simulation (§3.2); empty field reads 0
  std::uint8_t num_sats = 0;     // satellites used; empty field reads 0
  double hdop = 0;               // NaN when empty
  bool has_alt = false;
  double alt_msl_m = 0;
  bool has_geoid_sep = false;
  double geoid_sep_m = 0;          // geoid above the WGS-84 ellipsoid
  double dgps_age_s = 0;           // NaN when empty
  std::int16_t dgps_station = -1;  // 0..1023, -1 when empty
};

struct Rmc {
  std::int64_t rx_time_ns = 0;
  Talker talker;
  bool has_time = false;
  std::int64_t time_of_day_ns = 0;
  bool has_date = false;
  Date date;
  bool valid = false;  // status 'A' and FAA mode not 'N'; 'V' (warning) or empty: false
  bool has_position = false;
  double lat_deg = 0;
  double lon_deg = 0;
  bool has_speed = false;
  double speed_mps = 0;  // from knots: 1 kn = 1852/3600 m/s
  bool has_track = false;
  double track_deg = 0;  // true, 0..360; empty when stationary on many receivers
  bool has_mag_var = false;
  double mag_var_deg = 0;  // + east
  char faa_mode = '\0';    // NMEA 2.3+: A D E M S N (and F P R), '\0' when absent
  char nav_status = '\0';  // NMEA 4.1+, '\0' when absent
};

struct Vtg {
  std::int64_t rx_time_ns = 0;
  Talker talker;
  bool old_form = false;  // pre-3.01 form without unit letters (§3.4)
  bool has_track = false;
  double track_deg = 0;  // true
  bool has_track_mag = false;
  double track_mag_deg = 0;
  bool has_speed = false;
  double speed_mps = 0;  // from knots, or from km/h when the knots field is empty
  char faa_mode = '\0';
};

struct Gsa {
  static constexpr std::size_t kMaxPrns = 12;
  std::int64_t rx_time_ns = 0;
  Talker talker;
  char mode = '\0';           // 'A' automatic, 'M' manual
  std::uint8_t fix_type = 0;  // 1 none, 2 2D, 3 3D; 0 when empty
  std::uint8_t num_prns = 0;  // non-empty PRN slots, compacted to the front of prns
  std::array<std::uint16_t, kMaxPrns> prns{};
  double pdop = 0;  // NaN when empty
  double hdop = 0;
  double vdop = 0;
  std::uint8_t system_id = 0;  // NMEA 4.11 field 18; 0 when absent
};

struct GsvSatellite {
  std::uint16_t prn = 0;
  float elevation_deg = 0;  // NaN when empty
  float azimuth_deg = 0;    // true; NaN when empty
  float snr_db = 0;         // NaN when not tracked (empty); some MTK firmware sends decimals
};

struct Gsv {
  static constexpr std::size_t kMaxSatellites = 4;
  std::int64_t rx_time_ns = 0;
  Talker talker;
  std::uint8_t total_sentences = 0;  // 1..9 (NMEA 3.x allows 9 x 4 satellites)
  std::uint8_t sentence_number = 0;  // 1..total_sentences
  std::uint8_t sats_in_view = 0;
  std::uint8_t num_satellites = 0;  // blocks in this sentence, 0..4
  std::array<GsvSatellite, kMaxSatellites> satellites{};
  std::uint8_t signal_id = 0;  // NMEA 4.10 trailing field; 0 when absent
};

struct Gst {
  std::int64_t rx_time_ns = 0;
  Talker talker;
  bool has_time = false;
  std::int64_t time_of_day_ns = 0;
  double rms_m = 0;  // every figure NaN when empty
  double sigma_major_m = 0;
  double sigma_minor_m = 0;
  double orientation_deg = 0;  // of the major axis, from true north
  double sigma_lat_m = 0;
  double sigma_lon_m = 0;
  double sigma_alt_m = 0;
};

// $PMTK001,<cmd>,<flag>: the MTK acknowledgement (§3.6).
enum class AckFlag : std::uint8_t { invalid = 0, unsupported = 1, failed = 2, success = 3 };
[[nodiscard]] const char* to_string(AckFlag flag) noexcept;

struct PmtkAck {
  std::int64_t rx_time_ns = 0;
  std::uint16_t command = 0;  // the acknowledged PMTK command number, e.g. 220
  AckFlag flag = AckFlag::invalid;
};

enum class ErrorReason : std::uint8_t {
  bad_checksum,      // '*' present but the two hex digits are wrong or missing
  missing_checksum,  // no '*' and lenient_checksum is off
  malformed,         // good checksum, but a field fails its syntax or range check
  oversized,         // longer than max_sentence_chars
  truncated,         // interrupted by '$' or a non-printable byte before its end
};
[[nodiscard]] const char* to_string(ErrorReason reason) noexcept;

struct ParseError {
  ErrorReason reason = ErrorReason::malformed;
  std::uint64_t offset = 0;  // stream offset of the sentence's '$'
  std::uint8_t field = 0;    // for malformed: index of the offending field (address = 0)
};

using Message = std::variant<Gga, Rmc, Vtg, Gsa, Gsv, Gst, PmtkAck>;

static_assert(std::is_trivially_copyable_v<Gga> && std::is_trivially_copyable_v<Rmc> &&
              std::is_trivially_copyable_v<Vtg> && std::is_trivially_copyable_v<Gsa> &&
              std::is_trivially_copyable_v<Gsv> && std::is_trivially_copyable_v<Gst> &&
              std::is_trivially_copyable_v<PmtkAck> && std::is_trivially_copyable_v<Message>);

// Helpers for printing times: hh, mm, ss and ns of a time_of_day_ns.
struct TimeOfDay {
  int hour, minute, second;
  std::int64_t nanosecond;
};
[[nodiscard]] constexpr TimeOfDay split_time_of_day(std::int64_t time_of_day_ns) noexcept {
  const std::int64_t s = time_of_day_ns / 1'000'000'000;
  return {static_cast<int>(s / 3600), static_cast<int>(s / 60 % 60), static_cast<int>(s % 60),
          time_of_day_ns % 1'000'000'000};
}

}  // namespace fsae::drivers::nmea
