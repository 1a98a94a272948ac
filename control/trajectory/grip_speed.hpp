#pragma once
// The speed profile at the grip limit (issue 17 item 3): control/racing's quasi-steady-state
// profile (forward pass on traction and motor power, backward pass on braking, both inside the
// friction circle) on the map's waypoints, with a configured share of the grip, in place of
// speed_profile's curvature-only rule when [control.grip] rule = "grip". Built off the loop
// (it allocates inside compute_qss_profile); the loop reads the fixed-size SpeedProfile and
// scales it by the estimator's confidence (allocation-free).
//
// The car the profile drives is [vehicle.dynamics] (config/vehicle_dynamics.hpp, declared once
// for the simulator and the car), turned into control/racing's plain CarLimits by car_limits,
// which the lap-time bound's adapter (sim/tools/racing_inputs.hpp) calls too.

#include <cstdint>
#include <string>

#include "config/params.hpp"
#include "config/vehicle_dynamics.hpp"
#include "control/map/map_types.hpp"
#include "control/racing/car_limits.hpp"
#include "control/trajectory/speed_profile.hpp"

namespace fsae::control::trajectory {

enum class SpeedRule : std::uint8_t { curvature, grip };

struct GripSpeedParams {
  std::string rule;
  double grip_fraction;
  double sigma_good_m;
  double sigma_poor_m;
  double poor_fraction;
};

// The loop's copy: plain, trivially copyable.
struct GripSpeedConfig {
  SpeedRule rule = SpeedRule::curvature;
  double grip_fraction = 1.0;
  double sigma_good_m = 0.1;
  double sigma_poor_m = 1.0;
  double poor_fraction = 0.5;
  double decel_mps2 = 0.0;     // braking towards the next waypoint: grip or brakes, the lesser
  double top_speed_mps = 0.0;  // the car's
};

const config::Section<GripSpeedParams>& grip_speed_section();

// The car's figures as control/racing takes them: two driven motors (config::kDrivenMotors),
// the wheelbase from [vehicle]. The one place a CarLimits is filled from the declaration.
[[nodiscard]] racing::CarLimits car_limits(const config::VehicleDynamics& d, double wheelbase_m);

// Checks the keys together (sigma_poor_m above sigma_good_m, a car check_car_limits accepts);
// the error names them.
[[nodiscard]] map::Status make_grip_speed_config(const GripSpeedParams& p,
                                                 const racing::CarLimits& car,
                                                 GripSpeedConfig& out);

// The profile on the map's waypoints (curvature as build_speed_profile finds it, with
// c.curvature_span), each waypoint's own limit respected, an open map stopping at its end.
// Refuses (naming the waypoint or the figure) what compute_qss_profile refuses, e.g. two
// waypoints at one place. Off the loop: it allocates.
[[nodiscard]] map::Status build_grip_profile(const map::Map& m, const SpeedConfig& c,
                                             const racing::CarLimits& car, const GripSpeedConfig& g,
                                             SpeedProfile& out);

// The share of the configured grip the estimator's position sigma leaves: 1 at or below
// sigma_good_m, poor_fraction at or above sigma_poor_m, linear between; a non-finite sigma
// counts as poor.
[[nodiscard]] double confidence_fraction(const GripSpeedConfig& g, double sigma_m) noexcept;

// The loop's desired speed: the braking curve at decel_mps2 to waypoint `next`'s profiled
// speed, capped at the top speed, times sqrt(confidence_fraction) (a grip-limited corner speed
// goes with the square root of the grip), never below c.creep_speed_mps.
[[nodiscard]] double grip_desired_speed_mps(const SpeedProfile& p, const SpeedConfig& c,
                                            const GripSpeedConfig& g, std::size_t next,
                                            double distance_to_next_m,
                                            double position_sigma_m) noexcept;

}  // namespace fsae::control::trajectory
