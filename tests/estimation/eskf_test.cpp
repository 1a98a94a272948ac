// The error-state EKF against a closed-form drive (planar_truth.hpp) with seeded noise: it
// converges and tracks, compensates the GPS latency, rejects a glitch and recovers from a
// persistent jump, refuses poor fixes until the quality gate passes, flags an outage, and
// never touches the heap once running.
#include "estimation/eskf/eskf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "estimation/angles.hpp"
#include "rt/alloc_guard.hpp"
#include "tests/estimation/planar_truth.hpp"

namespace fsae::estimation {
namespace {

constexpr std::int64_t kMs = 1'000'000;

EskfParams params() {
  EskfParams p = eskf_section().defaults();
  p.gps_latency_s = 0.1;
  return p;
}

struct Errors {
  double pos_rms_m = 0, heading_rms_deg = 0, along_mean_m = 0, speed_rms_mps = 0;
  int n = 0;
};

// Runs IMU at 100 Hz and GPS at 5 Hz from 0 to end_s; `fix_hook` may edit or drop a fix
// (return false to drop). Errors are taken at every IMU step from from_s on, against the truth.
Errors run(Eskf& f, test::SensorModel& sensors, double from_s, double end_s,
           const std::function<bool(GpsInput&, double)>& fix_hook = {}) {
  Errors e;
  double sum_p2 = 0, sum_h2 = 0, sum_along = 0, sum_v2 = 0;
  std::vector<GpsInput> in_flight;  // fixes made but not yet arrived
  for (std::int64_t t = 0; t <= static_cast<std::int64_t>(end_s * 1000) * kMs; t += 10 * kMs) {
    if (t % (200 * kMs) == 0) {
      GpsInput fix = sensors.gps(t);
      if (!fix_hook || fix_hook(fix, static_cast<double>(t) * 1e-9)) in_flight.push_back(fix);
    }
    for (auto it = in_flight.begin(); it != in_flight.end();) {
      if (it->rx_time_ns <= t) {
        f.on_gps(*it);
        it = in_flight.erase(it);
      } else {
        ++it;
      }
    }
    f.on_imu(sensors.imu(t));
    const double ts = static_cast<double>(t) * 1e-9;
    if (ts < from_s) continue;
    const NavEstimate est = f.estimate(t);
    const test::Truth x = sensors.truth().at(ts);
    const double de = est.east_m - x.east_m, dn = est.north_m - x.north_m;
    sum_p2 += de * de + dn * dn;
    sum_along += de * std::sin(x.heading_rad) + dn * std::cos(x.heading_rad);
    const double dh = angle_diff(est.heading_rad, x.heading_rad) * kRadToDeg;
    sum_h2 += dh * dh;
    sum_v2 += (est.speed_mps - x.speed_mps) * (est.speed_mps - x.speed_mps);
    ++e.n;
  }
  e.pos_rms_m = std::sqrt(sum_p2 / e.n);
  e.heading_rms_deg = std::sqrt(sum_h2 / e.n);
  e.along_mean_m = sum_along / e.n;
  e.speed_rms_mps = std::sqrt(sum_v2 / e.n);
  return e;
}

TEST(Eskf, ConvergesAndTracksBetterThanTheGps) {
  test::SensorModel sensors({}, {}, 1);
  Eskf f(params());
  const Errors e = run(f, sensors, 10, 60);
  // GPS white noise of 1 m per axis is 1.41 m RMS in the plane.
  EXPECT_LT(e.pos_rms_m, 0.7) << "position RMS " << e.pos_rms_m;
  EXPECT_LT(e.heading_rms_deg, 1.0) << "heading RMS " << e.heading_rms_deg;
  EXPECT_LT(e.speed_rms_mps, 0.15);
  const NavEstimate end = f.estimate(60'000 * kMs);
  EXPECT_FALSE(end.stale());
  // The simulated gyro bias (0.004 rad/s) and magnetic error (3 deg) are learnt.
  EXPECT_NEAR(end.gyro_bias_radps, 0.004, 0.001);
  EXPECT_NEAR(end.heading_bias_rad * kRadToDeg, 3.0, 1.0);
  EXPECT_EQ(f.counters().resets, 0U);
  EXPECT_GT(end.pos_sigma_m, 0.0);
  EXPECT_LT(end.pos_sigma_m, 1.0);
}

TEST(Eskf, FusingFixesAtTheirEpochRemovesTheLatencyLag) {
  // At 10 m/s a fix 0.1 s old is 1 m behind the car. A filter told the latency fuses it at its
  // epoch; one told "no latency" lags along the track. Averaged over seeds, because 1 m of GPS
  // noise moves one run's mean by a few tenths.
  EskfParams naive = params();
  naive.gps_latency_s = 0;
  double compensated = 0, uncompensated = 0;
  constexpr int kSeeds = 6;
  for (unsigned seed = 20; seed < 20 + kSeeds; ++seed) {
    test::SensorModel a({}, {}, seed), b({}, {}, seed);
    Eskf fc(params()), fu(naive);
    compensated += run(fc, a, 10, 19.8).along_mean_m / kSeeds;  // the straight at cruise speed
    uncompensated += run(fu, b, 10, 19.8).along_mean_m / kSeeds;
  }
  EXPECT_NEAR(compensated, 0.0, 0.2) << "compensated along-track mean " << compensated;
  EXPECT_LT(uncompensated, -0.6) << "uncompensated lags: " << uncompensated;
}

TEST(Eskf, ShortGlitchIsRejectedAndAPersistentJumpResetsAfterResetAfterS) {
  test::SensorModel sensors({}, {}, 3);
  Eskf f(params());
  // 30 m east for 2 s from t = 30 s: gated out, the estimate stays with the truth.
  const Errors glitch = run(f, sensors, 31, 32, [](GpsInput& fix, double t) {
    if (t >= 30 && t < 32) fix.east_m += 30;
    return true;
  });
  EXPECT_LT(glitch.pos_rms_m, 1.5);
  EXPECT_GT(f.counters().pos_rejected, 5U);
  EXPECT_EQ(f.counters().resets, 0U);

  test::SensorModel jump_sensors({}, {}, 4);
  Eskf g(params());
  run(g, jump_sensors, 0, 45, [](GpsInput& fix, double t) {
    if (t >= 30) fix.east_m += 30;  // the receiver moved its solution for good
    return true;
  });
  EXPECT_EQ(g.counters().resets, 1U);
  const test::Truth x = jump_sensors.truth().at(45);
  EXPECT_NEAR(g.estimate(45'000 * kMs).east_m, x.east_m + 30, 2.0) << "follows the GPS again";
}

TEST(Eskf, PoorFixesAreNeverUsedAndTheGateWantsConsecutiveGoodOnes) {
  test::SensorModel sensors({}, {}, 5);
  EskfParams p = params();
  p.good_fixes_required = 5;
  Eskf f(p);
  run(f, sensors, 0, 3, [&](GpsInput& fix, double t) {
    if (t < 1.0) fix.num_sats = 4;  // below min_sats = 5
    return true;
  });
  EXPECT_GT(f.counters().gps_rejected_quality, 0U);
  EXPECT_FALSE(f.estimate(3'000 * kMs).not_initialised);

  // Exactly four good fixes: not yet.
  test::SensorModel s2({}, {}, 6);
  Eskf g(p);
  int sent = 0;
  run(g, s2, 0, 2, [&](GpsInput&, double) { return sent++ < 4; });
  EXPECT_TRUE(g.estimate(2'000 * kMs).not_initialised);
  test::SensorModel s3({}, {}, 6);
  Eskf h(p);
  sent = 0;
  run(h, s3, 0, 2, [&](GpsInput&, double) { return sent++ < 5; });
  EXPECT_FALSE(h.estimate(2'000 * kMs).not_initialised);
}

TEST(Eskf, OutageIsFlaggedAfterGpsStaleAfterSAndDeadReckoningCarriesOn) {
  test::SensorModel sensors({}, {}, 7);
  Eskf f(params());
  // The last fix fused has its epoch at 15.0 s and arrives at 15.1 s.
  run(f, sensors, 0, 17.0, [](GpsInput&, double t) { return t < 15.05; });
  EXPECT_FALSE(f.estimate(16'100 * kMs).gps_stale) << "1.0 s after arrival: at the limit";
  EXPECT_TRUE(f.estimate(16'110 * kMs).gps_stale);
  const test::Truth x = sensors.truth().at(17.0);
  const NavEstimate e = f.estimate(17'000 * kMs);
  EXPECT_LT(std::hypot(e.east_m - x.east_m, e.north_m - x.north_m), 2.0);
  EXPECT_TRUE(f.estimate(17'200 * kMs).imu_stale) << "no IMU after 17.0 s either";
}

TEST(Eskf, RejectsAHorizonShorterThanTheLatency) {
  EskfParams p = params();
  p.gps_latency_s = 0.2;
  p.horizon_delay_s = 0.1;
  EXPECT_THROW(Eskf{p}, std::invalid_argument);
}

// The first fix measures only the position; the other states start at the [estimation.eskf]
// init_* sigmas. Read at the first estimate, a horizon later, they have grown by little.
double first_vel_sigma_mps(const EskfParams& p) {
  test::SensorModel sensors({}, {}, 9);
  Eskf f(p);
  for (std::int64_t t = 0; t <= 5'000 * kMs; t += 10 * kMs) {
    if (t % (200 * kMs) == 0) {
      GpsInput fix = sensors.gps(t);
      fix.rx_time_ns = t;
      fix.course_rad.reset();  // no usable course: the velocity is not measured either
      f.on_gps(fix);
    }
    f.on_imu(sensors.imu(t));
    const NavEstimate e = f.estimate(t);
    if (!e.not_initialised) return e.vel_sigma_mps;
  }
  return NAN;
}

TEST(Eskf, InitialVelocitySigmaIsTheParameter) {
  for (const double sigma_mps : {0.5, 1.0, 4.0}) {
    EskfParams p = params();
    p.init_vel_sigma_mps = sigma_mps;
    const double got = first_vel_sigma_mps(p);
    EXPECT_GT(got, sigma_mps * 0.9) << "init_vel_sigma_mps = " << sigma_mps;
    EXPECT_LT(got, sigma_mps * 1.1) << "init_vel_sigma_mps = " << sigma_mps;
  }
}

TEST(Eskf, NoHeapCallsOnceRunning) {
  test::SensorModel sensors({}, {}, 8);
  Eskf f(params());
  std::vector<ImuInput> imu;
  std::vector<GpsInput> gps;
  for (std::int64_t t = 0; t < 40'000 * kMs; t += 10 * kMs) imu.push_back(sensors.imu(t));
  for (std::int64_t t = 0; t < 40'000 * kMs; t += 200 * kMs) gps.push_back(sensors.gps(t));
  ASSERT_TRUE(rt::alloc_counting_active());
  const rt::HeapCalls before = rt::thread_heap_calls();
  std::size_t g = 0;
  double sink = 0;
  for (const ImuInput& s : imu) {
    while (g < gps.size() && gps[g].rx_time_ns <= s.time_ns) f.on_gps(gps[g++]);
    f.on_imu(s);
    sink += f.estimate(s.time_ns).east_m;
  }
  EXPECT_EQ((rt::thread_heap_calls() - before).total(), 0U);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace fsae::estimation
