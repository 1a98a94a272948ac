#include "sim/devices/gps_emulator.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "drivers/nmea/nmea_parser.hpp"
#include "sim/devices/nmea_format.hpp"

namespace fsae::sim {
namespace {

constexpr double kKnotsPerMps = 3600.0 / 1852.0;
constexpr std::size_t kMaxCommandChars = 120;
// A fixed sky (PRN, elevation, azimuth, SNR) so GSV and GSA agree with each other.
constexpr int kSky[12][4] = {{2, 67, 42, 44},   {5, 45, 120, 41},  {7, 30, 250, 38},
                             {9, 72, 310, 45},  {13, 15, 80, 30},  {16, 52, 190, 42},
                             {20, 24, 20, 35},  {23, 38, 160, 39}, {26, 10, 280, 27},
                             {29, 60, 100, 43}, {30, 20, 330, 33}, {31, 48, 220, 40}};

std::string fmt(const char* f, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Concatenation by appending: g++ 12 -O3 raises a false -Wrestrict on chained operator+.
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

bool parse_int(std::string_view s, int& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}

}  // namespace

GpsEmulator::GpsEmulator(const GpsProfile& profile, const Datum& datum, std::uint64_t seed,
                         std::int64_t utc_at_zero_ns)
    : profile_(profile),
      datum_(datum),
      rng_(seed),
      utc_at_zero_ns_(utc_at_zero_ns),
      interval_ms_(profile.interval_ms),
      bias_e_(profile.bias_sigma_m, profile.bias_tau_s),
      bias_n_(profile.bias_sigma_m, profile.bias_tau_s),
      bias_u_(profile.bias_sigma_m * profile.vertical_factor, profile.bias_tau_s) {
  bias_e_.reset(rng_);
  bias_n_.reset(rng_);
  bias_u_.reset(rng_);
}

void GpsEmulator::receive(std::span<const std::uint8_t> bytes) {
  for (const std::uint8_t b : bytes) {
    if (b == '\n') {
      if (!line_overflow_) handle_line(line_);
      line_.clear();
      line_overflow_ = false;
    } else if (line_.size() < kMaxCommandChars) {
      line_ += static_cast<char>(b);
    } else if (!line_overflow_) {
      line_overflow_ = true;
      ++counters_.bad_lines;
    }
  }
}

void GpsEmulator::reply(int command, int flag) {
  char body[32];
  std::snprintf(body, sizeof body, "PMTK001,%d,%d", command, flag);
  nmea_format::append_sentence(pending_replies_, body);
  if (flag == 3) {
    ++counters_.commands_accepted;
  } else {
    ++counters_.commands_refused;
  }
}

// A real MTK drops a line whose checksum fails without answering; a good line with bad
// arguments gets flag 0 (invalid), one it does not implement flag 1.
void GpsEmulator::handle_line(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const auto star = line.rfind('*');
  if (line.size() < 4 || line[0] != '$' || star == std::string_view::npos ||
      star + 3 != line.size()) {
    ++counters_.bad_lines;
    return;
  }
  const std::string_view body = line.substr(1, star - 1);
  unsigned sum = 0;
  const auto r = std::from_chars(line.data() + star + 1, line.data() + line.size(), sum, 16);
  if (r.ec != std::errc{} || sum != drivers::nmea::xor_checksum(body)) {
    ++counters_.bad_lines;
    return;
  }
  if (body.substr(0, 4) != "PMTK" || body.size() < 7) {
    ++counters_.bad_lines;
    return;
  }
  int command = 0;
  if (!parse_int(body.substr(4, 3), command)) {
    ++counters_.bad_lines;
    return;
  }
  const std::string_view args = body.size() > 8 ? body.substr(8) : std::string_view{};
  if (command == 220) {
    int ms = 0;
    if (!parse_int(args, ms) || ms < 100 || ms > 10000) return reply(command, 0);
    // The emulated chip supports exactly the car's three rates.
    if (ms != 100 && ms != 200 && ms != 1000) return reply(command, 2);
    interval_ms_ = ms;
    return reply(command, 3);
  }
  if (command == 251) {  // baud: meaningless on a pty or USB CDC, accepted as the chip does
    int baud = 0;
    if (!parse_int(args, baud)) return reply(command, 0);
    return reply(command, 3);
  }
  if (command == 314) {
    if (args == "-1") {
      divisors_ = {1, 1, 1, 1, 5};
      return reply(command, 3);
    }
    std::array<int, 19> slots{};
    std::size_t n = 0, start = 0;
    while (n < slots.size() && start <= args.size()) {
      const auto comma = args.find(',', start);
      const auto field = args.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
      if (!parse_int(field, slots[n]) || slots[n] < 0 || slots[n] > 5) return reply(command, 0);
      ++n;
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    if (n < 6) return reply(command, 0);
    for (std::size_t i = 0; i < divisors_.size(); ++i) divisors_[i] = slots[i + 1];
    return reply(command, 3);
  }
  reply(command, 1);
}

void GpsEmulator::set_outage(std::int64_t from_ns, std::int64_t until_ns) {
  outage_from_ns_ = from_ns;
  outage_until_ns_ = until_ns;
}

void GpsEmulator::set_glitch(std::int64_t from_ns, std::int64_t until_ns, double east_m,
                             double north_m) {
  glitch_from_ns_ = from_ns;
  glitch_until_ns_ = until_ns;
  glitch_e_m_ = east_m;
  glitch_n_m_ = north_m;
}

std::int64_t GpsEmulator::next_output_ns() const {
  return next_epoch_ns_ + static_cast<std::int64_t>(profile_.latency_s * 1e9);
}

void GpsEmulator::poll(std::int64_t now_ns, const TruthHistory& truth, std::string& out) {
  out += pending_replies_;
  pending_replies_.clear();
  const std::int64_t interval_ns = static_cast<std::int64_t>(interval_ms_) * 1'000'000;
  // A rate change moves the schedule onto the new interval's grid from the next epoch on.
  if (next_epoch_ns_ % interval_ns != 0)
    next_epoch_ns_ += interval_ns - next_epoch_ns_ % interval_ns;
  while (!truth.empty() && next_output_ns() <= now_ns) {
    emit_fix(next_epoch_ns_, truth.at_or_before(next_epoch_ns_), out);
    next_epoch_ns_ += interval_ns;
  }
}

void GpsEmulator::emit_fix(std::int64_t epoch_ns, const Truth& t, std::string& out) {
  const auto& p = profile_;
  const double dt_s = static_cast<double>(epoch_ns - last_bias_ns_) * 1e-9;
  last_bias_ns_ = epoch_ns;
  const double be = bias_e_.step(rng_, dt_s), bn = bias_n_.step(rng_, dt_s);
  const double bu = bias_u_.step(rng_, dt_s);
  const bool in_glitch = epoch_ns >= glitch_from_ns_ && epoch_ns < glitch_until_ns_;
  GpsFixRecord& f = last_;
  f.epoch_ns = epoch_ns;
  f.valid = !(epoch_ns >= outage_from_ns_ && epoch_ns < outage_until_ns_);
  f.true_east_m = t.east_m;
  f.true_north_m = t.north_m;
  f.east_m = t.east_m + be + gaussian(rng_, p.white_sigma_m) + (in_glitch ? glitch_e_m_ : 0.0);
  f.north_m = t.north_m + bn + gaussian(rng_, p.white_sigma_m) + (in_glitch ? glitch_n_m_ : 0.0);
  f.up_m = t.up_m + bu + gaussian(rng_, p.white_sigma_m * p.vertical_factor);
  const double ve = t.ve_mps + gaussian(rng_, p.velocity_sigma_mps);
  const double vn = t.vn_mps + gaussian(rng_, p.velocity_sigma_mps);
  f.speed_mps = std::hypot(ve, vn);
  f.has_course = f.speed_mps >= p.course_min_speed_mps;
  f.course_deg = std::fmod(std::atan2(ve, vn) * 180.0 / M_PI + 360.0, 360.0);
  const Geodetic g = datum_.to_geodetic(f.east_m, f.north_m, f.up_m);
  f.lat_deg = g.lat_deg;
  f.lon_deg = g.lon_deg;
  ++counters_.fixes;

  const auto when = nmea_format::utc(utc_at_zero_ns_ + epoch_ns);
  const bool due[5] = {
      divisors_[0] > 0 && fix_index_ % static_cast<std::uint64_t>(divisors_[0]) == 0,
      divisors_[1] > 0 && fix_index_ % static_cast<std::uint64_t>(divisors_[1]) == 0,
      divisors_[2] > 0 && fix_index_ % static_cast<std::uint64_t>(divisors_[2]) == 0,
      divisors_[3] > 0 && fix_index_ % static_cast<std::uint64_t>(divisors_[3]) == 0,
      divisors_[4] > 0 && fix_index_ % static_cast<std::uint64_t>(divisors_[4]) == 0};
  ++fix_index_;
  const std::string lat = nmea_format::latitude(f.lat_deg, p.minute_decimals);
  const std::string lon = nmea_format::longitude(f.lon_deg, p.minute_decimals);
  const std::string knots = fmt("%.3f", f.speed_mps * kKnotsPerMps);
  const std::string course = f.has_course ? fmt("%.2f", f.course_deg) : std::string{};
  const char mode = p.fix_quality >= 2 ? 'D' : 'A';
  const std::string q = std::to_string(p.fix_quality);
  const std::string sats = std::to_string(p.satellites);
  if (due[2]) {  // GGA
    nmea_format::append_sentence(
        out, f.valid ? cat("GPGGA,", when.time, ",", lat, ",", lon, ",", q, ",", sats, ",",
                           fmt("%.2f", p.hdop), ",", fmt("%.1f", g.alt_m), ",M,0.0,M,,")
                     : cat("GPGGA,", when.time, ",,,,,0,0,,,M,,M,,"));
  }
  if (due[0]) {  // RMC
    nmea_format::append_sentence(
        out, f.valid ? cat("GPRMC,", when.time, ",A,", lat, ",", lon, ",", knots, ",", course, ",",
                           when.date, ",,,", std::string(1, mode))
                     : cat("GPRMC,", when.time, ",V,,,,,,,", when.date, ",,,N"));
  }
  if (due[1]) {  // VTG
    nmea_format::append_sentence(
        out, f.valid ? cat("GPVTG,", course, ",T,,M,", knots, ",N,", fmt("%.3f", f.speed_mps * 3.6),
                           ",K,", std::string(1, mode))
                     : std::string("GPVTG,,T,,M,,N,,K,N"));
  }
  if (due[3]) {  // GSA
    std::string body = cat("GPGSA,A,", f.valid ? "3" : "1");
    for (int i = 0; i < 12; ++i) {
      body += ',';
      if (f.valid && i < p.satellites) body += std::to_string(kSky[i][0]);
    }
    if (f.valid) {
      body += cat(",", fmt("%.2f", p.hdop * 1.3), ",", fmt("%.2f", p.hdop), ",",
                  fmt("%.2f", p.hdop * 0.9));
    } else {
      body += ",,,";
    }
    nmea_format::append_sentence(out, body);
  }
  if (due[4]) emit_gsv(out);
}

void GpsEmulator::emit_gsv(std::string& out) {
  const int in_view = 12;
  const int sentences = (in_view + 3) / 4;
  for (int s = 0; s < sentences; ++s) {
    std::string body = cat("GPGSV,", std::to_string(sentences), ",", std::to_string(s + 1), ",",
                           std::to_string(in_view));
    for (int i = s * 4; i < std::min(in_view, s * 4 + 4); ++i) {
      char block[32];
      // Satellites beyond those used are in view but not tracked: empty SNR.
      if (i < profile_.satellites && last_.valid) {
        std::snprintf(block, sizeof block, ",%02d,%02d,%03d,%02d", kSky[i][0], kSky[i][1],
                      kSky[i][2], kSky[i][3]);
      } else {
        std::snprintf(block, sizeof block, ",%02d,%02d,%03d,", kSky[i][0], kSky[i][1], kSky[i][2]);
      }
      body += block;
    }
    nmea_format::append_sentence(out, body);
  }
}

}  // namespace fsae::sim
