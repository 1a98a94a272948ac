#pragma once
// One GPS epoch from its NMEA sentences: an MTK sends RMC (speed, course, validity) and GGA (fix
// quality, satellites, HDOP, altitude) every epoch, and GST (error sigmas) when enabled. The
// sentences of one epoch share their UTC time; the epoch is complete when its RMC and GGA are
// both in (a GST of the same time, if it came first, is folded in). Protocol knowledge, so it
// lives with the parser: the epoch is the receiver's own figures (degrees, m/s), no estimation
// types. Pure, allocation-free; trivially copyable so epochs travel in SpscRings.

#include <cstdint>
#include <optional>
#include <type_traits>

#include "drivers/nmea/nmea_messages.hpp"

namespace fsae::drivers::nmea {

struct GpsEpoch {
  std::int64_t rx_time_ns = 0;      // read time of the epoch's last sentence (GGA or RMC)
  std::int64_t first_read_ns = 0;   // read time of its earliest sentence (GST included)
  std::int64_t time_of_day_ns = 0;  // the receiver's UTC time of the epoch, since 00:00:00
  bool valid = false;               // RMC status 'A' (and FAA mode not 'N') with a GGA position
  std::uint8_t fix_quality = 0;     // GGA's, 0 when not valid
  std::uint8_t num_sats = 0;
  double hdop = 99.0;  // GGA's; 99 when empty
  bool has_position = false;
  double lat_deg = 0;  // + north
  double lon_deg = 0;  // + east
  bool has_alt = false;
  double alt_m = 0;  // above the WGS-84 ellipsoid (MSL + geoid separation when sent)
  bool has_speed = false;
  double speed_mps = 0;
  bool has_track = false;
  double track_deg = 0;  // true course over ground; empty at standstill on many receivers
  bool has_sigma = false;
  double sigma_m = 0;  // GST: the larger of the latitude and longitude 1-sigma errors
};
static_assert(std::is_trivially_copyable_v<GpsEpoch>);

class GpsEpochAssembler {
 public:
  // Each returns the epoch the sentence completes, if it completes one. A sentence without a
  // time cannot be paired and is ignored.
  [[nodiscard]] std::optional<GpsEpoch> on_gga(const Gga& gga) noexcept;
  [[nodiscard]] std::optional<GpsEpoch> on_rmc(const Rmc& rmc) noexcept;
  void on_gst(const Gst& gst) noexcept;
  // Forgets the epoch being assembled (a new stream starts: the receiver was set up again).
  void reset() noexcept { *this = GpsEpochAssembler{}; }

 private:
  template <class Sentence>
  [[nodiscard]] std::optional<GpsEpoch> take(const Sentence& m, Sentence& slot,
                                             bool& have) noexcept;
  [[nodiscard]] std::optional<GpsEpoch> try_complete() const noexcept;
  void start_epoch(std::int64_t time_of_day_ns, std::int64_t rx_time_ns) noexcept;

  std::int64_t epoch_ns_ = -1;
  std::int64_t first_read_ns_ = 0;
  bool have_gga_ = false, have_rmc_ = false, emitted_ = false;
  Gga gga_{};
  Rmc rmc_{};
  bool have_sigma_ = false;
  double sigma_m_ = 0;
};

}  // namespace fsae::drivers::nmea
