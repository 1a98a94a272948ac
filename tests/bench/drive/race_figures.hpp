#pragma once
// Issue 17 item 5's figures for a drive: how close the car's body came to the track's edges and
// to the scenario's cones. The body is a rectangle car_width_m wide from overhang_m behind the
// rear axle to overhang_m ahead of the front axle (the simulated car's state is at its centre
// of mass); a cone is a disc of its footprint's half diagonal.

#include <cstddef>
#include <vector>

#include "control/racing/racing_params.hpp"
#include "sim/scenario/scenario.hpp"

namespace fsae::bench {

struct Body {
  double width_m = 1.4;
  double cg_to_front_m = 0.86;
  double cg_to_rear_m = 0.74;
  double overhang_m = 0.3;  // bumper beyond each axle (a typical FSAE nose and diffuser)
};

// Least distance from any of the body's four corners inside the road to the nearer edge there
// (negative: that corner is over the edge). x_m, y_m: centre of mass in the scenario's ENU;
// yaw_rad: ENU, counter-clockwise from east.
[[nodiscard]] double edge_clearance_m(const sim::Track& track, const Body& body, double x_m,
                                      double y_m, double yaw_rad);

// Least distance between the body's rectangle and each cone's disc (<= 0: touching), one per
// obstacle, in the scenario's order.
void cone_clearances_m(const std::vector<sim::Obstacle>& cones, const Body& body, double x_m,
                       double y_m, double yaw_rad, std::vector<double>& out);

// The scenario's minimum-lap-time bound (control/racing) for the simulated car it is driven
// with; NaN, said on stderr, when the bound refuses the track.
[[nodiscard]] double lap_bound_s(const sim::Scenario& scenario,
                                 const control::racing::RacingConfig& racing);

// The scenario car's body, [control.racing]'s width.
[[nodiscard]] Body body_of(const sim::Scenario& scenario,
                           const control::racing::RacingConfig& racing);

}  // namespace fsae::bench
