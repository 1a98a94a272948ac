#include "drivers/nmea/gps_epoch.hpp"

#include <algorithm>
#include <cmath>

namespace fsae::drivers::nmea {

void GpsEpochAssembler::start_epoch(std::int64_t time_of_day_ns, std::int64_t rx_time_ns) noexcept {
  if (time_of_day_ns != epoch_ns_) {
    epoch_ns_ = time_of_day_ns;
    have_gga_ = have_rmc_ = emitted_ = have_sigma_ = false;
    first_read_ns_ = rx_time_ns;
  }
  first_read_ns_ = std::min(first_read_ns_, rx_time_ns);
}

template <class Sentence>
std::optional<GpsEpoch> GpsEpochAssembler::take(const Sentence& m, Sentence& slot,
                                                bool& have) noexcept {
  if (!m.has_time) return std::nullopt;  // cannot be paired with the epoch's other sentence
  start_epoch(m.time_of_day_ns, m.rx_time_ns);
  slot = m;
  have = true;
  auto e = try_complete();
  if (e) emitted_ = true;
  return e;
}

std::optional<GpsEpoch> GpsEpochAssembler::on_gga(const Gga& gga) noexcept {
  return take(gga, gga_, have_gga_);
}

std::optional<GpsEpoch> GpsEpochAssembler::on_rmc(const Rmc& rmc) noexcept {
  return take(rmc, rmc_, have_rmc_);
}

void GpsEpochAssembler::on_gst(const Gst& gst) noexcept {
  if (!gst.has_time) return;
  start_epoch(gst.time_of_day_ns, gst.rx_time_ns);
  if (std::isfinite(gst.sigma_lat_m) && std::isfinite(gst.sigma_lon_m)) {
    have_sigma_ = true;
    sigma_m_ = std::max(gst.sigma_lat_m, gst.sigma_lon_m);
  }
}

std::optional<GpsEpoch> GpsEpochAssembler::try_complete() const noexcept {
  if (!have_gga_ || !have_rmc_ || emitted_) return std::nullopt;
  GpsEpoch e;
  e.rx_time_ns = std::max(gga_.rx_time_ns, rmc_.rx_time_ns);
  e.first_read_ns = first_read_ns_;
  e.time_of_day_ns = epoch_ns_;
  // A fix without a position, or one the receiver marks invalid, keeps its figures but reads
  // not valid with quality 0: the filter's quality gate counts it and resets its run of good
  // fixes.
  e.valid = gga_.has_position && rmc_.valid;
  e.fix_quality = e.valid ? gga_.fix_quality : 0;
  e.num_sats = gga_.num_sats;
  e.hdop = std::isfinite(gga_.hdop) ? gga_.hdop : 99.0;
  e.has_position = gga_.has_position;
  e.lat_deg = gga_.lat_deg;
  e.lon_deg = gga_.lon_deg;
  e.has_alt = gga_.has_alt;
  e.alt_m = gga_.has_alt ? gga_.alt_msl_m + (gga_.has_geoid_sep ? gga_.geoid_sep_m : 0) : 0;
  e.has_speed = rmc_.has_speed;
  e.speed_mps = rmc_.speed_mps;
  e.has_track = rmc_.has_track;
  e.track_deg = rmc_.track_deg;
  e.has_sigma = have_sigma_;
  e.sigma_m = sigma_m_;
  return e;
}

}  // namespace fsae::drivers::nmea
