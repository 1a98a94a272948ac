#pragma once
// From the GPS's NMEA sentences to the filters' GpsInput: an MTK sends RMC (speed, course,
// validity) and GGA (fix quality, satellites, HDOP, altitude) for every epoch, and GST (error
// sigmas) when enabled. Sentences of one epoch share their UTC time; a fix is complete when its
// RMC and GGA are both in (GST, if it came first, is folded in). Positions go into the map frame
// through GeoFrame. Kept out of the pure estimation library (style.md §1): this is the one place
// that knows both the drivers' messages and the filters' inputs.

#include <cstdint>
#include <optional>

#include "drivers/nmea/nmea_messages.hpp"
#include "estimation/eskf/eskf_types.hpp"
#include "estimation/frames/geo_frame.hpp"

namespace fsae::estimation {

class GpsFixAssembler {
 public:
  explicit GpsFixAssembler(const GeoFrame& frame) : frame_(frame) {}

  // Each returns the fix the sentence completes, if it completes one.
  std::optional<GpsInput> on_gga(const drivers::nmea::Gga& gga) noexcept;
  std::optional<GpsInput> on_rmc(const drivers::nmea::Rmc& rmc) noexcept;
  void on_gst(const drivers::nmea::Gst& gst) noexcept;

  // The raw fix in degrees, for logging and the benchmarks' "raw GPS" row.
  [[nodiscard]] const Geodetic& last_geodetic() const noexcept { return last_geodetic_; }

 private:
  std::optional<GpsInput> try_complete() noexcept;
  void start_epoch(std::int64_t time_of_day_ns) noexcept;

  GeoFrame frame_;
  std::int64_t epoch_ns_ = -1;
  bool have_gga_ = false, have_rmc_ = false, emitted_ = false;
  drivers::nmea::Gga gga_{};
  drivers::nmea::Rmc rmc_{};
  std::optional<double> gst_sigma_m_;
  Geodetic last_geodetic_{};
};

}  // namespace fsae::estimation
