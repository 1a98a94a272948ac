#pragma once
// Feed-forward of the speed profile's planned acceleration into throttle and brake. The PIDs
// alone act on the speed error, so they lag a profile that brakes at the grip limit: the brake
// PID starts only past its dead band and climbs at its rate limit, and the throttle PID's
// integral is the throttle (fsae-bench-drive, 2026-12-21: 0.33 g peak longitudinal on grip
// runs that plan 0.9 g of braking). The feed-forward asks for the force the planned
// acceleration needs on the car of [vehicle.dynamics] (mass, resistances, the motors' force at the
// speed, the brakes' full force) and the PIDs correct what is left.

#include "config/params.hpp"
#include "control/racing/car_limits.hpp"

namespace fsae::control::controllers {

struct LongitudinalFfConfig {
  double gain;  // share of the planned force fed forward (0 = the PIDs alone)
  // The planned acceleration is read this long ahead of the car, so the brake's hydraulic lag
  // ([vehicle.dynamics] brake_lag_s 0.15 s) is spent before the braking curve, not on it.
  double preview_s;
  // The braking feed-forward assumes the car is on the profile: it fades out as the car falls
  // this far below the desired speed, so a car already slower coasts back onto the curve instead
  // of braking further (and none is fed at the creep speed's floor, where the PIDs bring an
  // open map's car to its last waypoint).
  double brake_fade_mps;
};

const config::Section<LongitudinalFfConfig>& longitudinal_section();

struct LongitudinalFf {
  double throttle = 0.0;  // 0..1 of the motors' force at this speed
  double brake = 0.0;     // 0..1 of the full brake force
  double force_n = 0.0;   // the planned force the two come from (for logging)
};

// Force m a + drag + rolling resistance: positive through the motors (a share of
// racing::drive_force_n at the speed), negative through the brakes (of brake_force_max_n);
// both times c.gain and clamped to 0..1. Non-finite input gives no feed-forward.
[[nodiscard]] LongitudinalFf longitudinal_feedforward(const LongitudinalFfConfig& c,
                                                      const racing::CarLimits& car,
                                                      double accel_mps2, double speed_mps) noexcept;

}  // namespace fsae::control::controllers
