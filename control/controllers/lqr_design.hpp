#pragma once
// The LQR's gain table, designed OFF the loop (when parameters are loaded): for each speed of
// the table, the continuous error model (Rajamani §2.5, axle cornering stiffnesses) with a
// first-order steering servo, discretised exactly (zero-order hold, matrix exponential) at the
// loop's period, and the discrete Riccati equation iterated to convergence. Allocates; never
// call it from the loop.

#include <Eigen/Core>
#include <string>

#include "control/controllers/lqr_lateral.hpp"

namespace fsae::control::controllers {

// The car as the model sees it: mass, inertia, stiffnesses and servo lag from [vehicle.dynamics],
// the geometry from [vehicle] (both declared once, read by the simulator's car too).
struct LqrModel {
  double mass_kg;
  double yaw_inertia_kgm2;
  double cornering_stiffness_front_npr;  // both front tyres together
  double cornering_stiffness_rear_npr;
  double wheelbase_m;
  double cg_to_front_m;
  double steer_lag_s;
};

// Bryson's rule: each weight is 1 / (the deviation accepted)^2.
struct LqrWeights {
  double lateral_error_m;
  double lateral_rate_mps;
  double heading_error_rad;
  double heading_rate_radps;
  double steer_rad;  // the command's cost
  // ... or, where less, the steer that gives this lateral acceleration (kinematically, L a / v^2):
  // at speed the same angle turns the car far harder, and gains that ignore it ask full lock at
  // 20 m/s for a 0.5 m offset and, rate-limited, diverge.
  double steer_lateral_accel_mps2;
};

struct LqrDesign {
  LqrModel model;
  LqrWeights weights;
  double min_speed_mps;  // first table speed (the dynamic model needs some speed)
  double max_speed_mps;  // the table reaches at least this
  double speed_step_mps;
  double step_s;  // the loop period the gains are designed for
  double max_steer_angle_rad;
  double rate_limit_per_s;
};

using LqrMatrix = Eigen::Matrix<double, int{kLqrStates}, int{kLqrStates}>;
using LqrVector = Eigen::Matrix<double, int{kLqrStates}, 1>;

// x+ = a x + b u + e (yaw rate the path asks, left positive), over one step.
struct LqrDiscreteModel {
  LqrMatrix a;
  LqrVector b;
  LqrVector e;
};

// The continuous model at a speed (> 0), same layout (for the tests' steady-state check).
[[nodiscard]] LqrDiscreteModel lqr_continuous_model(const LqrModel& m, double speed_mps);
[[nodiscard]] LqrDiscreteModel lqr_discrete_model(const LqrModel& m, double speed_mps,
                                                  double step_s);

struct LqrDesignResult {
  std::string error;  // empty when every speed has finite, stabilising gains
  int max_iterations_used = 0;
};

// Fills `out` (table, limits). On an error the table is left unusable (count 0) and the error
// names the speed and what failed.
[[nodiscard]] LqrDesignResult design_lqr(const LqrDesign& d, LqrConfig& out);

}  // namespace fsae::control::controllers
