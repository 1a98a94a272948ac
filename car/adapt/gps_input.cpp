#include "car/adapt/gps_input.hpp"

#include "estimation/angles.hpp"

namespace fsae::car::adapt {

estimation::Geodetic geodetic_of(const drivers::nmea::GpsEpoch& epoch) noexcept {
  return {epoch.lat_deg, epoch.lon_deg, epoch.has_alt ? epoch.alt_m : 0.0};
}

estimation::GpsInput to_gps_input(const drivers::nmea::GpsEpoch& epoch,
                                  const estimation::GeoFrame& frame,
                                  double steer_right_rad) noexcept {
  estimation::GpsInput f;
  f.rx_time_ns = epoch.rx_time_ns;
  // Not valid (no position, or the receiver's warning) reaches the filter as quality 0, which
  // its quality gate counts; the assembler already zeroed it.
  f.fix_quality = epoch.fix_quality;
  f.num_sats = epoch.num_sats;
  f.hdop = epoch.hdop;
  if (epoch.has_sigma) f.pos_sigma_m = epoch.sigma_m;
  if (epoch.has_position) {
    const estimation::Enu e = frame.to_enu(geodetic_of(epoch));
    f.east_m = e.east_m;
    f.north_m = e.north_m;
  }
  f.speed_mps = epoch.has_speed ? epoch.speed_mps : 0.0;
  if (epoch.has_track) f.course_rad = epoch.track_deg * estimation::kDegToRad;
  f.steer_rad = steer_right_rad;
  return f;
}

}  // namespace fsae::car::adapt
