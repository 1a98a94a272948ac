// The speed profile against closed forms (a straight, a circle) and the friction circle at
// every point of the committed tracks' lines.
#include "control/racing/qss_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "racing_fixtures.hpp"

namespace fsae::control::racing {
namespace {

using test::frictionless_car;
using test::simulated_car;

constexpr double kG = 9.81;

SpeedProfile straight_profile(const CarLimits& car, double length_m, double ds_m) {
  const auto n = static_cast<std::size_t>(std::lround(length_m / ds_m)) + 1;
  const std::vector<double> kappa(n, 0.0), ds(n - 1, ds_m);
  SpeedProfile p;
  compute_qss_profile(kappa, ds, car, ProfileOptions{}, p);
  return p;
}

// From rest on a straight: torque-limited at 2 T G / (r m) up to the speed where 2 P / v meets
// it, then power-limited (m v^2 dv = P ds), then held at top speed. Written here from the
// sim's figures, independently of the code.
TEST(RacingProfile, StraightFollowsTorqueThenPowerThenTopSpeed) {
  const CarLimits car = frictionless_car();
  const double m = car.mass_kg, power_w = 2 * car.motor_power_max_w;
  const double torque_force_n =
      2 * car.motor_torque_max_nm * car.motor_gear_ratio / car.wheel_radius_m;
  ASSERT_LT(torque_force_n / m, car.friction_coefficient * kG);  // the motors limit, not grip
  const double v_corner = power_w / torque_force_n;
  const double s_corner = v_corner * v_corner * m / (2 * torque_force_n);
  const double ds = 0.05;
  const SpeedProfile p = straight_profile(car, 300, ds);
  double worst_rel = 0;
  for (std::size_t i = 1; i < p.speed_mps.size(); ++i) {
    const double s = static_cast<double>(i) * ds;
    double expect = s < s_corner
                        ? std::sqrt(2 * torque_force_n / m * s)
                        : std::cbrt(std::pow(v_corner, 3) + 3 * power_w * (s - s_corner) / m);
    expect = std::min(expect, car.top_speed_mps);
    worst_rel = std::max(worst_rel, std::abs(p.speed_mps[i] - expect) / expect);
  }
  // The forward step takes the force at the segment's start: an error of order ds / s.
  EXPECT_LT(worst_rel, 0.01);
  EXPECT_DOUBLE_EQ(p.speed_mps.back(), car.top_speed_mps);
  // Time: torque phase v_c / a, power phase m (v^2 - v_c^2) / (2 P), then cruise.
  const double v_top = car.top_speed_mps;
  const double s_top = s_corner + m * (std::pow(v_top, 3) - std::pow(v_corner, 3)) / (3 * power_w);
  const double t = v_corner / (torque_force_n / m) +
                   m * (v_top * v_top - v_corner * v_corner) / (2 * power_w) +
                   (300 - s_top) / v_top;
  EXPECT_NEAR(p.lap_time_s, t, 0.005 * t);
  EXPECT_NEAR(p.peak_accel_mps2, torque_force_n / m, 1e-9);
}

// With drag the car tops out where the power meets drag and rolling resistance.
TEST(RacingProfile, StraightWithDragTopsOutWherePowerMeetsResistance) {
  CarLimits car = simulated_car();
  car.top_speed_mps = 60;  // out of the way
  const double power_w = 2 * car.motor_power_max_w;
  const double k_drag = 0.5 * car.air_density_kgpm3 * car.drag_area_m2;
  const double roll_n = car.rolling_resistance * car.mass_kg * kG;
  // Solve P / v = k v^2 + roll by bisection.
  double lo = 1, hi = 60;
  for (int i = 0; i < 100; ++i) {
    const double v = 0.5 * (lo + hi);
    (power_w / v > k_drag * v * v + roll_n ? lo : hi) = v;
  }
  const SpeedProfile p = straight_profile(car, 5000, 1.0);
  EXPECT_NEAR(p.speed_mps.back(), lo, 0.01 * lo);
  EXPECT_LT(p.speed_mps.back(), lo);
}

// A circle at the grip limit: v = sqrt(f mu g R) everywhere and a lap of 2 pi R / v.
TEST(RacingProfile, CircleRunsAtTheGripLimit) {
  const CarLimits car = frictionless_car();
  const double r = 15;
  const int n = 2000;
  for (const double fraction : {1.0, 0.6}) {
    const std::vector<double> kappa(n, 1.0 / r);
    const std::vector<double> ds(n, 2 * std::numbers::pi * r / n);
    ProfileOptions o;
    o.closed = true;
    o.grip_fraction = fraction;
    SpeedProfile p;
    compute_qss_profile(kappa, ds, car, o, p);
    const double v = std::sqrt(fraction * car.friction_coefficient * kG * r);
    ASSERT_LT(v, car.top_speed_mps);
    for (const double s : p.speed_mps) EXPECT_NEAR(s, v, 1e-9);
    EXPECT_NEAR(p.lap_time_s, 2 * std::numbers::pi * r / v, 1e-9);
    EXPECT_NEAR(p.peak_lat_accel_mps2, fraction * car.friction_coefficient * kG, 1e-9);
    EXPECT_TRUE(p.converged);
  }
}

// Every segment inside the friction circle at both of its ends, inside the motors and brakes.
// Rolling resistance does not depend on speed, so the tyre force is exactly m a + roll.
void expect_inside_the_circle(const CarLimits& car, const std::vector<double>& kappa,
                              const std::vector<double>& ds, bool closed, double fraction) {
  ProfileOptions o;
  o.closed = closed;
  o.grip_fraction = fraction;
  SpeedProfile p;
  compute_qss_profile(kappa, ds, car, o, p);
  ASSERT_TRUE(p.converged);
  const double limit = fraction * car.friction_coefficient * kG;
  const double roll_n = car.rolling_resistance * car.mass_kg * kG;
  const std::size_t n = kappa.size();
  int braking = 0, driving = 0;
  for (std::size_t i = 0; i < ds.size(); ++i) {
    const std::size_t j = (i + 1) % n;
    const double a =
        (p.speed_mps[j] * p.speed_mps[j] - p.speed_mps[i] * p.speed_mps[i]) / (2 * ds[i]);
    const double tyre_n = car.mass_kg * a + roll_n;
    for (const std::size_t end : {i, j}) {
      const double ay = p.speed_mps[end] * p.speed_mps[end] * std::abs(kappa[end]);
      ASSERT_LE(ay, limit * (1 + 1e-12)) << "point " << end;
      const double share = std::hypot(tyre_n / (car.mass_kg * limit), ay / limit);
      ASSERT_LE(share, 1 + 1e-9) << "segment " << i << " at point " << end;
    }
    if (tyre_n > 0) {
      ASSERT_LE(tyre_n, drive_force_n(car, p.speed_mps[i]) * (1 + 1e-12)) << "segment " << i;
      ++driving;
    } else {
      ASSERT_LE(-tyre_n, car.brake_force_max_n * (1 + 1e-12)) << "segment " << i;
      ++braking;
    }
  }
  EXPECT_GT(braking, 0);  // the check saw both kinds of segment
  EXPECT_GT(driving, 0);
}

TEST(RacingProfile, FrictionCircleHoldsAtEveryPointOfTheCommittedTracks) {
  CarLimits car = simulated_car();
  car.drag_area_m2 = 0;  // speed-dependent drag would make the tyre force depend on the pass
  RacingConfig rc = test::default_racing();
  rc.line_search = false;  // any line will do; the minimum-curvature one is found quickest
  for (const char* name : {"paper-loop", "autocross"}) {
    SCOPED_TRACE(name);
    const auto scenario = test::committed_scenario(name);
    const LapBound b = compute_lap_bound(sim::tools::track_input_from(scenario.track), car, rc);
    for (const double fraction : {1.0, 0.7}) {
      expect_inside_the_circle(car, b.line.curvature_1pm, b.line.segment_m, true, fraction);
    }
  }
}

TEST(RacingProfile, OpenLineStopsWhereAsked) {
  const CarLimits car = simulated_car();
  const std::vector<double> kappa(101, 0.0), ds(100, 1.0);
  ProfileOptions o;
  o.start_speed_mps = 5;
  o.end_speed_mps = 0;
  SpeedProfile p;
  compute_qss_profile(kappa, ds, car, o, p);
  EXPECT_DOUBLE_EQ(p.speed_mps.front(), 5);
  EXPECT_DOUBLE_EQ(p.speed_mps.back(), 0);
  // The last metre brakes at the brakes' force plus rolling resistance (drag is 0 at the end).
  const double decel =
      (car.brake_force_max_n + car.rolling_resistance * car.mass_kg * kG) / car.mass_kg;
  EXPECT_NEAR(p.speed_mps[99], std::sqrt(2 * decel * 1.0), 1e-9);
}

TEST(RacingProfile, BadInputIsNamed) {
  const CarLimits car = simulated_car();
  SpeedProfile p;
  const std::vector<double> k3(3, 0.0), ds2(2, 1.0), ds3(3, 1.0);
  ProfileOptions closed;
  closed.closed = true;
  EXPECT_THROW(
      {
        try {
          compute_qss_profile(k3, ds2, car, closed, p);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("2 segment lengths for 3 points"), std::string::npos)
              << e.what();
          throw;
        }
      },
      std::invalid_argument);
  ProfileOptions over;
  over.grip_fraction = 1.01;
  EXPECT_THROW(compute_qss_profile(k3, ds2, car, over, p), std::invalid_argument);
  over.grip_fraction = 0;
  EXPECT_THROW(compute_qss_profile(k3, ds2, car, over, p), std::invalid_argument);
  const std::vector<double> bad_ds{1.0, -1.0};
  EXPECT_THROW(compute_qss_profile(k3, bad_ds, car, ProfileOptions{}, p), std::invalid_argument);
  CarLimits massless = car;
  massless.mass_kg = 0;
  EXPECT_THROW(compute_qss_profile(k3, ds2, massless, ProfileOptions{}, p), std::invalid_argument);
  // A car with no way to move off the start.
  ProfileOptions stopped;
  stopped.end_speed_mps = 0;
  const std::vector<double> k2(2, 0.0), ds1(1, 1.0);
  EXPECT_THROW(
      {
        try {
          compute_qss_profile(k2, ds1, car, stopped, p);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("cannot move"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument)
      << "a 1 m line from rest to a stop has 0 m/s at both ends";
}

}  // namespace
}  // namespace fsae::control::racing
