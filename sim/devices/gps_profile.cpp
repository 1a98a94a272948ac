#include "sim/devices/gps_profile.hpp"

namespace fsae::sim {

const config::Section<GpsProfile>& gps_profile_section() {
  using P = GpsProfile;
  using config::integer;
  using config::real;
  // Position: the paper measured a 1.5 m mean deviation from the mean position over 40 min.
  // For a circular Gaussian of per-axis sigma s the mean distance from the centre is
  // s * sqrt(pi / 2), so s = 1.5 / 1.2533 = 1.197 m. Over a 40 min window a bias with
  // tau = 120 s keeps about 0.905 of its variance away from the window's own mean
  // (1 - 2 tau / T + 2 tau^2 / T^2), so 0.905 b^2 + w^2 = 1.197^2 with w = 0.3 m gives
  // b = 1.22 m. tests/sim/gps_emulator_test.cpp checks the 1.5 m figure over 40 min runs.
  // Velocity: 0.1 m/s per axis makes the course noise about atan(0.1 / v): ~6 deg at 1 m/s,
  // ~1 deg at 5 m/s, growing as speed falls as in the paper's Figure 2.
  static const config::Section<P> section{
      "gps",
      {
          integer("fix_quality", &P::fix_quality, "", 1, 5, 1,
                  "GGA fix quality while a fix is held (1 GPS, 2 DGPS, 4 RTK fixed, 5 float)"),
          real("bias_sigma_m", &P::bias_sigma_m, "m", 0, 100, 1.22,
               "Horizontal Gauss-Markov bias, stationary sigma per axis"),
          real("bias_tau_s", &P::bias_tau_s, "s", 0, 100000, 120, "Bias correlation time"),
          real("white_sigma_m", &P::white_sigma_m, "m", 0, 100, 0.3,
               "Horizontal white position noise per axis"),
          real("vertical_factor", &P::vertical_factor, "", 0, 10, 1.5,
               "Vertical error sigma as a multiple of the horizontal"),
          real("velocity_sigma_mps", &P::velocity_sigma_mps, "m/s", 0, 10, 0.1,
               "White noise on each horizontal velocity component"),
          // 0.4 m/s: MTK's static-navigation threshold range starts around here; with 0.1 m/s
          // velocity noise a car at rest exceeds it with probability exp(-8), so a stationary
          // car sends no course, as the paper observed ("fails to change and jitters").
          real("course_min_speed_mps", &P::course_min_speed_mps, "m/s", 0, 10, 0.4,
               "Reported speed below which the course field is left empty"),
          real("latency_s", &P::latency_s, "s", 0, 1, 0.1, "Fix epoch to output on the wire"),
          integer("minute_decimals", &P::minute_decimals, "", 2, 8, 4,
                  "Decimals of the lat/lon minutes (MTK: 4, about 0.18 m)"),
          integer("satellites", &P::satellites, "", 4, 12, 8, "Satellites used in the fix"),
          real("hdop", &P::hdop, "", 0.5, 20, 1.1, "Horizontal dilution of precision"),
          integer("interval_ms", &P::interval_ms, "ms", 100, 1000, 200,
                  "Fix interval at power-up (the car ran 5 Hz)"),
      }};
  return section;
}

GpsProfile rtk_gps_profile() {
  GpsProfile p = gps_profile_section().defaults();
  // RTK fixed: centimetre-level errors (a typical receiver's 1 cm + 1 ppm horizontal spec).
  p.fix_quality = 4;
  p.bias_sigma_m = 0.01;
  p.bias_tau_s = 60;
  p.white_sigma_m = 0.008;
  p.velocity_sigma_mps = 0.02;
  p.course_min_speed_mps = 0.1;
  p.latency_s = 0.05;
  p.minute_decimals = 7;  // 7 decimals of minutes is about 0.2 mm
  p.satellites = 12;
  p.hdop = 0.7;
  return p;
}

}  // namespace fsae::sim
