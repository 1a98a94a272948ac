#include "estimation/from_drivers/gps_fix_assembler.hpp"

#include <algorithm>
#include <cmath>

#include "estimation/angles.hpp"

namespace fsae::estimation {

void GpsFixAssembler::start_epoch(std::int64_t time_of_day_ns) noexcept {
  if (time_of_day_ns == epoch_ns_) return;
  epoch_ns_ = time_of_day_ns;
  have_gga_ = have_rmc_ = emitted_ = false;
  gst_sigma_m_.reset();
}

std::optional<GpsInput> GpsFixAssembler::on_gga(const drivers::nmea::Gga& gga) noexcept {
  if (!gga.has_time) return std::nullopt;  // cannot be paired with its RMC
  start_epoch(gga.time_of_day_ns);
  gga_ = gga;
  have_gga_ = true;
  return try_complete();
}

std::optional<GpsInput> GpsFixAssembler::on_rmc(const drivers::nmea::Rmc& rmc) noexcept {
  if (!rmc.has_time) return std::nullopt;
  start_epoch(rmc.time_of_day_ns);
  rmc_ = rmc;
  have_rmc_ = true;
  return try_complete();
}

void GpsFixAssembler::on_gst(const drivers::nmea::Gst& gst) noexcept {
  if (!gst.has_time) return;
  start_epoch(gst.time_of_day_ns);
  if (std::isfinite(gst.sigma_lat_m) && std::isfinite(gst.sigma_lon_m)) {
    gst_sigma_m_ = std::max(gst.sigma_lat_m, gst.sigma_lon_m);
  }
}

std::optional<GpsInput> GpsFixAssembler::try_complete() noexcept {
  if (!have_gga_ || !have_rmc_ || emitted_) return std::nullopt;
  emitted_ = true;
  GpsInput f;
  f.rx_time_ns = std::max(gga_.rx_time_ns, rmc_.rx_time_ns);
  // A fix without a position, or one the receiver marks invalid, reaches the filter with fix
  // quality 0: its quality gate counts it and resets its run of good fixes.
  const bool usable = gga_.has_position && rmc_.valid;
  f.fix_quality = usable ? gga_.fix_quality : 0;
  f.num_sats = gga_.num_sats;
  f.hdop = std::isfinite(gga_.hdop) ? gga_.hdop : 99.0;
  f.pos_sigma_m = gst_sigma_m_;
  if (gga_.has_position) {
    Geodetic g{gga_.lat_deg, gga_.lon_deg, 0};
    if (gga_.has_alt) g.alt_m = gga_.alt_msl_m + (gga_.has_geoid_sep ? gga_.geoid_sep_m : 0);
    last_geodetic_ = g;
    const Enu e = frame_.to_enu(g);
    f.east_m = e.east_m;
    f.north_m = e.north_m;
  }
  f.speed_mps = rmc_.has_speed ? rmc_.speed_mps : 0.0;
  if (rmc_.has_track) f.course_rad = rmc_.track_deg * kDegToRad;
  return f;
}

}  // namespace fsae::estimation
