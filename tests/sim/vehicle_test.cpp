// Physical sanity of the vehicle model. Expected figures are computed here from the declared
// parameters and textbook formulas, independently of the model's code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/vehicle/vehicle_model.hpp"

namespace fsae::sim {
namespace {

VehicleParams defaults() {
  return vehicle_section().defaults();
}

// Runs for duration_s with fixed inputs.
void run(VehicleModel& car, const ActuatorInputs& in, double duration_s) {
  const auto steps = static_cast<int>(duration_s / car.params().step_s);
  for (int i = 0; i < steps; ++i) car.step(in);
}

bool finite(const VehicleState& s) {
  return std::isfinite(s.x_m) && std::isfinite(s.y_m) && std::isfinite(s.yaw_rad) &&
         std::isfinite(s.vx_mps) && std::isfinite(s.vy_mps) && std::isfinite(s.yaw_rate_radps) &&
         std::isfinite(s.ax_body_mps2) && std::isfinite(s.ay_body_mps2);
}

// Holds a speed with a proportional throttle/brake so steady-state cornering can be measured.
void hold_speed_and_steer(VehicleModel& car, double speed_mps, double steer_rad,
                          double duration_s) {
  const auto steps = static_cast<int>(duration_s / car.params().step_s);
  for (int i = 0; i < steps; ++i) {
    const double err = speed_mps - car.speed_mps();
    ActuatorInputs in;
    in.steer_target_rad = steer_rad;
    in.throttle_frac = std::clamp(0.15 + 2.0 * err, 0.0, 1.0);
    in.brake_frac = err < -0.5 ? 0.2 : 0.0;
    car.step(in);
  }
}

// Least-squares circle through the path points (Kasa's algebraic fit): solves
// x^2 + y^2 = 2 cx x + 2 cy y + c for cx, cy, c by the normal equations (Cramer's rule).
double path_radius(VehicleModel& car, double duration_s) {
  const int n = 2000;
  const auto steps = static_cast<int>(duration_s / car.params().step_s / n);
  const double speed = car.speed_mps();
  ActuatorInputs in;
  in.steer_target_rad = car.state().steer_rad;
  double m[3][3] = {}, r[3] = {};
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < steps; ++k) {
      in.throttle_frac = std::clamp(0.15 + 2.0 * (speed - car.speed_mps()), 0.0, 1.0);
      car.step(in);
    }
    const double x = car.state().x_m, y = car.state().y_m;
    const double row[3] = {2 * x, 2 * y, 1.0};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) m[a][b] += row[a] * row[b];
      r[a] += row[a] * (x * x + y * y);
    }
  }
  const auto det = [](const double q[3][3]) {
    return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) -
           q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
           q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
  };
  double sol[3];
  for (int c = 0; c < 3; ++c) {
    double q[3][3];
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) q[a][b] = b == c ? r[a] : m[a][b];
    }
    sol[c] = det(q) / det(m);
  }
  return std::sqrt(sol[2] + sol[0] * sol[0] + sol[1] * sol[1]);
}

TEST(Vehicle, FullThrottleSettlesJustBelowTopSpeed) {
  VehicleModel car(defaults());
  ActuatorInputs in;
  in.throttle_frac = 1.0;
  run(car, in, 60.0);
  const double kmh = car.speed_mps() * 3.6;
  std::printf("top speed %.2f km/h\n", kmh);
  // The REV car: 80 km/h top speed (paper). Drag must hold it below the speed limit.
  EXPECT_GT(kmh, 75.0);
  EXPECT_LT(kmh, 81.0);
  EXPECT_NEAR(car.state().y_m, 0.0, 1e-9);  // straight: no lateral drift
  EXPECT_TRUE(finite(car.state()));
  // Settled: a further 5 s adds less than 0.1 km/h.
  run(car, in, 5.0);
  EXPECT_NEAR(car.speed_mps() * 3.6, kmh, 0.1);
}

TEST(Vehicle, AccelerationFromRestIsTorqueLimited) {
  const auto p = defaults();
  VehicleModel car(p);
  ActuatorInputs in;
  in.throttle_frac = 1.0;
  run(car, in, 1.0);
  // Expected: 2 motors x torque x ratio / radius, less rolling resistance, over the mass; the
  // motor lag costs about motor_lag_s of that second.
  const double a = (2 * p.motor_torque_max_nm * p.motor_gear_ratio / p.wheel_radius_m -
                    p.rolling_resistance * p.mass_kg * 9.81) /
                   p.mass_kg;
  EXPECT_NEAR(car.speed_mps(), a * (1.0 - p.motor_lag_s), 0.1 * a);
}

TEST(Vehicle, KinematicCircleAtWalkingPace) {
  const auto p = defaults();
  VehicleModel car(p);
  const double delta = 0.3;
  hold_speed_and_steer(car, 1.5, delta, 10.0);
  ASSERT_NEAR(car.state().steer_rad, delta, 1e-6);
  ASSERT_EQ(car.state().blend_fraction, 0.0);
  const double b = p.wheelbase_m - p.cg_to_front_m;
  // Centre of mass on a circle about the rear-axle line's instant centre.
  const double expected = std::hypot(b, p.wheelbase_m / std::tan(delta));
  const double radius = path_radius(car, 20.0);
  std::printf("kinematic radius %.3f m, expected %.3f m\n", radius, expected);
  EXPECT_NEAR(radius, expected, 0.03 * expected);
}

TEST(Vehicle, DynamicCircleMatchesLinearUndersteerFormula) {
  // Soft front tyres make the understeer large enough to tell the models apart (~35 %).
  auto p = defaults();
  p.cornering_stiffness_front_npr = 12000;
  VehicleModel car(p);
  const double delta = 0.05;
  const double v = 10.0;
  hold_speed_and_steer(car, v, delta, 15.0);
  ASSERT_EQ(car.state().blend_fraction, 1.0);
  const double a = p.cg_to_front_m;
  const double b = p.wheelbase_m - a;
  // Steady-state linear bicycle: delta = L / R + K ay with K = m / L (b / Cf - a / Cr).
  const double k = p.mass_kg / p.wheelbase_m *
                   (b / p.cornering_stiffness_front_npr - a / p.cornering_stiffness_rear_npr);
  const double expected = (p.wheelbase_m + k * v * v) / delta;
  const double radius = path_radius(car, 20.0);
  std::printf("dynamic radius %.3f m, expected %.3f m, kinematic %.3f m\n", radius, expected,
              p.wheelbase_m / delta);
  EXPECT_NEAR(radius, expected, 0.03 * expected);
  EXPECT_GT(radius, 1.2 * p.wheelbase_m / delta);
  // Lateral acceleration reported by the body frame agrees with v^2 / R.
  EXPECT_NEAR(car.state().ay_body_mps2, car.speed_mps() * car.speed_mps() / radius, 0.1);
}

TEST(Vehicle, BrakingDistanceFromFifteenMetresPerSecond) {
  const auto p = defaults();
  VehicleModel car(p);
  car.reset(VehicleState{.vx_mps = 15.0});
  ActuatorInputs in;
  in.brake_frac = 1.0;
  int steps = 0;
  while (car.speed_mps() > 0 && steps < 100000) {
    car.step(in);
    ++steps;
  }
  ASSERT_LT(steps, 100000);
  // Lower bound: full force from the first instant; upper bound: the whole lag spent coasting.
  const double decel = p.brake_force_max_n / p.mass_kg;
  const double ideal = 15.0 * 15.0 / (2 * decel);
  std::printf("braking distance %.2f m, ideal %.2f m\n", car.state().x_m, ideal);
  EXPECT_GT(car.state().x_m, ideal * 0.9);
  EXPECT_LT(car.state().x_m, ideal + 15.0 * p.brake_lag_s * 1.5);
  // It stays stopped: the brake never pushes the car backwards.
  run(car, in, 2.0);
  EXPECT_EQ(car.speed_mps(), 0.0);
}

TEST(Vehicle, StandstillWithAnyInputStaysFinite) {
  VehicleModel car(defaults());
  ActuatorInputs in;
  in.steer_target_rad = 1.0;  // beyond lock: clamped
  in.brake_frac = 1.0;
  run(car, in, 5.0);
  EXPECT_TRUE(finite(car.state()));
  EXPECT_EQ(car.state().x_m, 0.0);
  EXPECT_NEAR(car.state().steer_rad, car.params().steer_lock_rad, 1e-9);
  in = ActuatorInputs{};
  in.steer_target_rad = std::nan("");
  in.throttle_frac = std::nan("");
  run(car, in, 1.0);
  EXPECT_TRUE(finite(car.state()));
}

TEST(Vehicle, SteeringSlewIsRateLimited) {
  const auto p = defaults();
  VehicleModel car(p);
  ActuatorInputs in;
  in.steer_target_rad = p.steer_lock_rad;
  // Just before lock/rate the wheel cannot have reached lock; well after, it has.
  run(car, in, 0.9 * p.steer_lock_rad / p.steer_rate_max_radps);
  EXPECT_LT(car.state().steer_rad, 0.91 * p.steer_lock_rad);
  run(car, in, 0.1 * p.steer_lock_rad / p.steer_rate_max_radps + 6 * p.steer_lag_s);
  EXPECT_NEAR(car.state().steer_rad, p.steer_lock_rad, 0.01 * p.steer_lock_rad);
}

TEST(Vehicle, TripRelayOpenCutsDrive) {
  VehicleModel car(defaults());
  ActuatorInputs in;
  in.throttle_frac = 1.0;
  in.drive_power = false;
  run(car, in, 2.0);
  EXPECT_EQ(car.speed_mps(), 0.0);
}

TEST(Vehicle, AdvanceToTakesWholeFixedSteps) {
  VehicleModel car(defaults());
  EXPECT_EQ(car.advance_to(10'500'000, {}), 10);
  EXPECT_EQ(car.state().time_ns, 10'000'000);
  EXPECT_EQ(car.advance_to(10'900'000, {}), 0);
}

TEST(Vehicle, RejectsInconsistentGeometry) {
  auto p = defaults();
  p.cg_to_front_m = p.wheelbase_m;
  EXPECT_THROW(VehicleModel{p}, std::invalid_argument);
}

}  // namespace
}  // namespace fsae::sim
