#pragma once
// An MTK GPS (the car's QStarz) as a pure model: PMTK commands in, NMEA out, time passed in.
//
// Fixes are taken at whole multiples of the fix interval (5 Hz at power-up; PMTK220 sets
// 1, 5 or 10 Hz and is answered with PMTK001) and leave the device latency_s later. Each fix
// carries GGA, RMC, VTG and GSA; GSV every 5th fix (the MTK default; PMTK314 changes the
// divisors). Errors: Gauss-Markov bias plus white noise on position, white noise on velocity
// (so the course is noisier at low speed), no course below course_min_speed_mps.
// Outages send "no fix" sentences (what an MTK sends with no satellites); glitches add a
// position step for a while.

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "sim/devices/geodesy.hpp"
#include "sim/devices/gps_profile.hpp"
#include "sim/devices/noise.hpp"
#include "sim/devices/truth_history.hpp"

namespace fsae::sim {

struct GpsFixRecord {  // the last fix, for tests and the truth log
  std::int64_t epoch_ns = 0;
  bool valid = false;
  double true_east_m = 0, true_north_m = 0;
  double east_m = 0, north_m = 0, up_m = 0;  // as reported, in the datum's ENU frame
  double lat_deg = 0, lon_deg = 0;
  double speed_mps = 0;
  bool has_course = false;
  double course_deg = 0;
};

struct GpsCounters {
  std::uint64_t fixes = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_refused = 0;  // PMTK001 flag 0..2
  std::uint64_t bad_lines = 0;         // no '$', bad or missing checksum, too long: no reply
};

class GpsEmulator {
 public:
  // utc_at_zero_ns: UTC (ns since 1970) at simulation time 0.
  GpsEmulator(const GpsProfile& profile, const Datum& datum, std::uint64_t seed,
              std::int64_t utc_at_zero_ns);

  // Bytes from the host (PMTK commands); replies are queued for the next poll().
  void receive(std::span<const std::uint8_t> bytes);

  // Appends to out everything due by now_ns: acknowledgements, then any fixes whose epoch +
  // latency has passed. truth must cover the fix epochs (it keeps the recent past).
  void poll(std::int64_t now_ns, const TruthHistory& truth, std::string& out);

  // Fault injection (fsae-sim ctl): fixes with an epoch in [from, until) are affected.
  void set_outage(std::int64_t from_ns, std::int64_t until_ns);
  void set_glitch(std::int64_t from_ns, std::int64_t until_ns, double east_m, double north_m);

  [[nodiscard]] int interval_ms() const { return interval_ms_; }
  [[nodiscard]] std::int64_t next_output_ns() const;
  [[nodiscard]] const GpsFixRecord& last_fix() const { return last_; }
  [[nodiscard]] const GpsCounters& counters() const { return counters_; }
  [[nodiscard]] const GpsProfile& profile() const { return profile_; }

 private:
  void handle_line(std::string_view line);
  void reply(int command, int flag);
  void emit_fix(std::int64_t epoch_ns, const Truth& t, std::string& out);
  void emit_gsv(std::string& out);

  GpsProfile profile_;
  Datum datum_;
  Rng rng_;
  std::int64_t utc_at_zero_ns_;
  int interval_ms_;
  std::int64_t next_epoch_ns_ = 0;
  std::int64_t last_bias_ns_ = 0;
  GaussMarkov bias_e_, bias_n_, bias_u_;
  // Divisors: RMC, VTG, GGA, GSA, GSV (PMTK314 slots 1..5).
  std::array<int, 5> divisors_{1, 1, 1, 1, 5};
  std::uint64_t fix_index_ = 0;
  std::int64_t outage_from_ns_ = 0, outage_until_ns_ = 0;
  std::int64_t glitch_from_ns_ = 0, glitch_until_ns_ = 0;
  double glitch_e_m_ = 0, glitch_n_m_ = 0;
  std::string line_;
  bool line_overflow_ = false;
  std::string pending_replies_;
  GpsFixRecord last_;
  GpsCounters counters_;
};

}  // namespace fsae::sim
