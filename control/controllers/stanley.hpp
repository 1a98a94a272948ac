#pragma once
// Stanley lateral control (Hoffmann et al., ACC 2007): steer by the heading error to the path
// plus atan(k e / (v_soft + v)) of the front axle's cross-track error e. Selectable instead of
// the heading PID in [control.steering].

namespace fsae::control::controllers {

struct StanleyConfig {
  double gain_per_s;           // k: how fast cross-track error decays (1/s)
  double softening_mps;        // keeps the cross-track term finite at standstill
  double max_steer_angle_rad;  // road-wheel angle at full lock, to normalise to -1..1
  double rate_limit_per_s;     // normalised steering change per second; 0 = none
};

struct StanleyState {
  double output = 0.0;
  double heading_term_rad = 0.0;
  double cross_track_term_rad = 0.0;
};

// heading error = wrap(path_heading - heading) (compass, positive = turn right); cross_track_m
// positive = front axle left of the path. Returns normalised steering, -1 left .. +1 right.
double stanley_step(const StanleyConfig& c, StanleyState& s, double path_heading_rad,
                    double heading_rad, double cross_track_m, double speed_mps, double dt_s);

}  // namespace fsae::control::controllers
