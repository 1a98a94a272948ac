#pragma once
// A GPS epoch (the receiver's figures, drivers/nmea) to the filters' GpsInput: the position into
// the run's ENU frame through GeoFrame, the course to radians. Pure, allocation-free.

#include "drivers/nmea/gps_epoch.hpp"
#include "estimation/eskf/eskf_types.hpp"
#include "estimation/frames/geo_frame.hpp"

namespace fsae::car::adapt {

// `steer_right_rad`: the front wheels' angle at the epoch's arrival, clockwise positive (the
// low-level feedback; 0 when none).
[[nodiscard]] estimation::GpsInput to_gps_input(const drivers::nmea::GpsEpoch& epoch,
                                                const estimation::GeoFrame& frame,
                                                double steer_right_rad = 0.0) noexcept;

// The epoch's position as a geodetic point (altitude 0 when the receiver sent none).
[[nodiscard]] estimation::Geodetic geodetic_of(const drivers::nmea::GpsEpoch& epoch) noexcept;

}  // namespace fsae::car::adapt
