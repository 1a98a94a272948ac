// fsae-decode's NMEA face: one JSON object per message. Times: RMC carries a date, so its
// time_utc is a full ISO 8601 instant ("2010-06-03T14:52:43.000Z", null without a date or a
// time). GGA and GST carry no date, so their time_utc is the UTC time of day ("14:52:43.000Z");
// the decoder does not borrow a date from an earlier RMC because that is wrong across midnight.
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/stream_decoder.hpp"

namespace fsae::drivers {
namespace {

using nlohmann::ordered_json;
namespace n = nmea;

// Values rounded so they print as short decimals: 1e-8 deg is about 1 mm on the ground (the
// MTK's 4 minute decimals resolve 0.18 m); 1e-6 m/s is far below the 0.01 kn resolution.
ordered_json number(double v, double scale) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * scale) / scale;
}
ordered_json maybe(bool has, double v, double scale) {
  return has ? number(v, scale) : ordered_json(nullptr);
}
constexpr double kDeg = 1e8;
constexpr double kSpeed = 1e6;
constexpr double kExact = 1e9;  // values parsed straight from decimal text

std::string time_text(std::int64_t time_of_day_ns) {
  const n::TimeOfDay t = n::split_time_of_day(time_of_day_ns);
  std::array<char, 24> buf{};
  std::snprintf(buf.data(), buf.size(), "%02d:%02d:%02d.%03dZ", t.hour, t.minute, t.second,
                static_cast<int>(t.nanosecond / 1'000'000));
  return buf.data();
}

ordered_json time_of_day(bool has, std::int64_t ns) {
  return has ? ordered_json(time_text(ns)) : ordered_json(nullptr);
}

ordered_json head(const char* type, n::Talker talker) {
  return {{"type", type}, {"talker", std::string(talker.view())}};
}

ordered_json to_json(const n::Rmc& m) {
  ordered_json j = head("RMC", m.talker);
  if (m.has_time && m.has_date) {
    std::array<char, 16> date{};
    std::snprintf(date.data(), date.size(), "%04d-%02d-%02dT", m.date.year, m.date.month,
                  m.date.day);
    j["time_utc"] = std::string(date.data()) + time_text(m.time_of_day_ns);
  } else {
    j["time_utc"] = nullptr;
  }
  j["valid"] = m.valid;
  j["lat_deg"] = maybe(m.has_position, m.lat_deg, kDeg);
  j["lon_deg"] = maybe(m.has_position, m.lon_deg, kDeg);
  j["speed_mps"] = maybe(m.has_speed, m.speed_mps, kSpeed);
  j["track_deg"] = maybe(m.has_track, m.track_deg, kExact);
  return j;
}

ordered_json to_json(const n::Gga& m) {
  ordered_json j = head("GGA", m.talker);
  j["time_utc"] = time_of_day(m.has_time, m.time_of_day_ns);
  j["lat_deg"] = maybe(m.has_position, m.lat_deg, kDeg);
  j["lon_deg"] = maybe(m.has_position, m.lon_deg, kDeg);
  j["fix_quality"] = m.fix_quality;
  j["num_sats"] = m.num_sats;
  j["hdop"] = number(m.hdop, kExact);
  j["alt_msl_m"] = maybe(m.has_alt, m.alt_msl_m, kExact);
  j["geoid_sep_m"] = maybe(m.has_geoid_sep, m.geoid_sep_m, kExact);
  j["dgps_age_s"] = number(m.dgps_age_s, kExact);
  j["dgps_station"] = m.dgps_station < 0 ? ordered_json(nullptr) : ordered_json(m.dgps_station);
  return j;
}

ordered_json to_json(const n::Vtg& m) {
  ordered_json j = head("VTG", m.talker);
  j["track_deg"] = maybe(m.has_track, m.track_deg, kExact);
  j["track_mag_deg"] = maybe(m.has_track_mag, m.track_mag_deg, kExact);
  j["speed_mps"] = maybe(m.has_speed, m.speed_mps, kSpeed);
  return j;
}

ordered_json to_json(const n::Gsa& m) {
  ordered_json j = head("GSA", m.talker);
  j["fix_type"] = m.fix_type;
  ordered_json prns = ordered_json::array();
  for (std::size_t i = 0; i < m.num_prns; ++i) prns.push_back(m.prns[i]);
  j["prns"] = prns;
  j["pdop"] = number(m.pdop, kExact);
  j["hdop"] = number(m.hdop, kExact);
  j["vdop"] = number(m.vdop, kExact);
  return j;
}

ordered_json to_json(const n::Gsv& m) {
  ordered_json j = head("GSV", m.talker);
  j["sentence_number"] = m.sentence_number;
  j["total_sentences"] = m.total_sentences;
  j["sats_in_view"] = m.sats_in_view;
  ordered_json sats = ordered_json::array();
  for (std::size_t i = 0; i < m.num_satellites; ++i) {
    const n::GsvSatellite& s = m.satellites[i];
    // float fields: 2 decimals is what any receiver sends.
    sats.push_back({{"prn", s.prn},
                    {"elevation_deg", number(s.elevation_deg, 100)},
                    {"azimuth_deg", number(s.azimuth_deg, 100)},
                    {"snr_db", number(s.snr_db, 100)}});
  }
  j["satellites"] = sats;
  return j;
}

ordered_json to_json(const n::Gst& m) {
  ordered_json j = head("GST", m.talker);
  j["time_utc"] = time_of_day(m.has_time, m.time_of_day_ns);
  j["rms_m"] = number(m.rms_m, kExact);
  j["sigma_major_m"] = number(m.sigma_major_m, kExact);
  j["sigma_minor_m"] = number(m.sigma_minor_m, kExact);
  j["orientation_deg"] = number(m.orientation_deg, kExact);
  j["sigma_lat_m"] = number(m.sigma_lat_m, kExact);
  j["sigma_lon_m"] = number(m.sigma_lon_m, kExact);
  j["sigma_alt_m"] = number(m.sigma_alt_m, kExact);
  return j;
}

ordered_json to_json(const n::PmtkAck& m) {
  return {{"type", "PMTK001"},
          {"command", m.command},
          {"flag", static_cast<int>(m.flag)},
          {"flag_name", n::to_string(m.flag)}};
}

ordered_json to_json(const n::ParseError& e) {
  return {{"type", "error"}, {"reason", n::to_string(e.reason)}, {"offset", e.offset}};
}

class NmeaDecoder final : public StreamDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, const JsonSink& emit) override {
    parser_.feed(bytes, [&](const auto& m) { emit(to_json(m)); });
  }
  [[nodiscard]] ParserCounters counters() const override { return parser_.counters(); }

 private:
  n::Parser parser_;
};

}  // namespace

std::unique_ptr<StreamDecoder> make_nmea_decoder() {
  return std::make_unique<NmeaDecoder>();
}

}  // namespace fsae::drivers
