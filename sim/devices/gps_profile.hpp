#pragma once
// Error and output profile of the emulated MTK GPS, [gps] in a scenario. The declared defaults
// are the consumer receiver (the car's QStarz BT-Q818X); rtk_gps_profile() is an RTK fixed
// receiver. The derivation of each default is in gps_profile.cpp.

#include <string>

#include "config/params.hpp"

namespace fsae::sim {

struct GpsProfile {
  int fix_quality;              // GGA field 6: 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float
  double bias_sigma_m;          // horizontal Gauss-Markov bias, per axis, stationary sigma
  double bias_tau_s;            // its correlation time
  double white_sigma_m;         // horizontal white noise per axis
  double vertical_factor;       // vertical error sigma / horizontal
  double velocity_sigma_mps;    // white noise on each horizontal velocity component
  double course_min_speed_mps;  // below this reported speed the course field is left empty
  double latency_s;             // fix epoch to first byte on the wire
  int minute_decimals;          // decimals of lat/lon minutes (MTK: 4)
  int satellites;               // satellites used
  double hdop;
  int interval_ms;  // power-up fix interval (PMTK220 changes it)
};

const config::Section<GpsProfile>& gps_profile_section();

// Consumer defaults with the RTK receiver's figures ("profile = rtk" in a scenario).
GpsProfile rtk_gps_profile();

}  // namespace fsae::sim
