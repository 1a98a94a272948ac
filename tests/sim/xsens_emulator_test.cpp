// The Xsens emulator configured by our own XsensConfigurator and decoded by our XsensParser,
// against the truth it was given and its configured noise statistics.
#include "sim/devices/xsens_emulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "drivers/xsens/xsens_commands.hpp"
#include "drivers/xsens/xsens_configurator.hpp"
#include "drivers/xsens/xsens_params.hpp"
#include "drivers/xsens/xsens_parser.hpp"

namespace fsae::sim {
namespace {

namespace xs = drivers::xsens;
constexpr std::int64_t kMs = 1'000'000;
constexpr double kDeg = M_PI / 180.0;

XsensImuParams quiet(std::string model = "legacy") {
  auto p = xsens_imu_section().defaults();
  p.model = std::move(model);
  p.gyro_noise_dps_rthz = p.gyro_bias_sigma_dps = p.gyro_bias_walk_dps_rts = 0;
  p.accel_noise_mps2_rthz = p.accel_bias_sigma_mps2 = p.accel_bias_walk_mps2_rts = 0;
  p.heading_wander_sigma_deg = 0;
  return p;
}

struct Rig {
  Rig(const XsensImuParams& p, const xs::XsensDeviceSetup& setup, std::uint64_t seed = 1)
      : imu(p, seed),
        cfg(setup, xs::ConfiguratorTiming{}),
        truth(100),
        parser(xs::XsensParserConfig{setup.legacy, xs::kMaxPayloadCapacity}) {
    imu.power_on(0);
  }

  // 1 ms steps; the host runs the configurator when `configure` is set.
  void run_to(std::int64_t t_ns, bool configure = true) {
    while (now_ns < t_ns) {
      now_ns += step_ns;
      Truth t;
      t.time_ns = now_ns;
      t.yaw_rad = yaw_rad;
      t.yaw_rate_radps = yaw_rate_radps;
      t.ax_body_mps2 = ax_mps2;
      truth.push(t);
      if (configure) {
        while (auto frame = cfg.poll(now_ns)) imu.receive(frame->span(), now_ns);
      }
      std::string out;
      imu.poll(now_ns, truth, out);
      parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()),
                  [&](const auto& m) {
                    using T = std::decay_t<decltype(m)>;
                    if constexpr (std::is_same_v<T, xs::XsensData>) data.push_back(m);
                    if constexpr (std::is_same_v<T, xs::XsensReply>) {
                      replies.push_back(m);
                      cfg.on_reply(m, now_ns);
                    }
                    if constexpr (std::is_same_v<T, xs::ParseError>) ++errors;
                  });
    }
  }

  XsensEmulator imu;
  xs::XsensConfigurator cfg;
  TruthHistory truth;
  xs::XsensParser parser;
  std::int64_t now_ns = 0;
  std::int64_t step_ns = kMs;  // host and truth step; 10 ms keeps the long runs quick
  double yaw_rad = 0, yaw_rate_radps = 0, ax_mps2 = 0;
  std::vector<xs::XsensData> data;
  std::vector<xs::XsensReply> replies;
  int errors = 0;
};

xs::XsensDeviceSetup legacy_setup() {
  return xs::make_device_setup(xs::xsens_params().defaults());  // the car's matrix + NED
}

xs::XsensDeviceSetup mtdata2_setup(const std::string& orientation, const std::string& precision) {
  auto p = xs::xsens_params().defaults();
  p.mode = "mtdata2";
  p.mtdata2_orientation = orientation;
  p.mtdata2_precision = precision;
  p.mtdata2_frame = "enu";
  p.mtdata2_free_accel = true;
  return xs::make_device_setup(p);
}

TEST(XsensEmulator, OurConfiguratorBringsUpTheLegacyCarSetup) {
  Rig rig(quiet(), legacy_setup());
  rig.yaw_rad = 30 * kDeg;  // ENU: 30 deg north of east = compass 60 deg
  rig.yaw_rate_radps = 0.2;
  rig.ax_mps2 = 1.5;
  rig.cfg.start(0);
  rig.run_to(1000 * kMs);
  ASSERT_TRUE(rig.cfg.done()) << rig.cfg.error();
  EXPECT_EQ(rig.cfg.device_id(), 0x00500123u);
  EXPECT_GE(rig.cfg.wakeups(), 1u);  // the power-up WakeUp was answered
  ASSERT_GT(rig.data.size(), 10u);
  EXPECT_EQ(rig.errors, 0);
  const auto& d = rig.data.back();
  EXPECT_EQ(d.frame, xs::CoordinateFrame::ned);
  ASSERT_TRUE(d.present.rotation && d.present.accel && d.present.gyro && d.present.sample_counter);
  // NED: the first column of R_LS is the sensor x axis, (north, east, down) = (sin 30, cos 30, 0).
  EXPECT_NEAR(std::atan2(d.R_LS[3], d.R_LS[0]) / kDeg, 60.0, 1e-4);
  EXPECT_NEAR(d.accel_mps2[0], 1.5, 1e-5);
  EXPECT_NEAR(d.accel_mps2[2], 9.81, 1e-5);
  EXPECT_NEAR(d.gyro_radps[2], 0.2, 1e-6);
  // 100 Hz with a counter that steps by one.
  const auto n = rig.data.size();
  EXPECT_EQ(
      static_cast<std::uint16_t>(rig.data[n - 1].sample_counter - rig.data[n - 11].sample_counter),
      10);
}

TEST(XsensEmulator, Mk4Mtdata2InEveryPrecisionDecodesToTruth) {
  for (const char* precision : {"float32", "fixed12_20", "fixed16_32", "float64"}) {
    Rig rig(quiet("mk4"), mtdata2_setup("quaternion", precision));
    rig.yaw_rad = -100 * kDeg;
    rig.ax_mps2 = -2.0;
    rig.cfg.start(0);
    rig.run_to(1000 * kMs);
    ASSERT_TRUE(rig.cfg.done()) << precision << ": " << rig.cfg.error();
    ASSERT_FALSE(rig.data.empty());
    const auto& d = rig.data.back();
    EXPECT_EQ(d.source, xs::DataSource::mtdata2);
    EXPECT_EQ(d.frame, xs::CoordinateFrame::enu);
    ASSERT_TRUE(d.present.quaternion && d.present.free_accel && d.present.packet_counter);
    // ENU quaternion of a pure yaw: (cos(yaw/2), 0, 0, sin(yaw/2)).
    EXPECT_NEAR(2 * std::atan2(d.quaternion_LS[3], d.quaternion_LS[0]) / kDeg, -100.0, 1e-3)
        << precision;
    EXPECT_NEAR(d.free_accel_mps2[0], -2.0 * std::cos(-100 * kDeg), 1e-4) << precision;
    EXPECT_NEAR(d.accel_mps2[2], 9.81, 1e-4) << precision;
  }
}

TEST(XsensEmulator, EulerOutputMatchesTruth) {
  Rig rig(quiet("mk4"), mtdata2_setup("euler", "float32"));
  rig.yaw_rad = 135 * kDeg;
  rig.cfg.start(0);
  rig.run_to(1000 * kMs);
  ASSERT_TRUE(rig.cfg.done()) << rig.cfg.error();
  EXPECT_NEAR(rig.data.back().euler_deg[2], 135.0, 1e-3);
  EXPECT_NEAR(rig.data.back().euler_deg[0], 0.0, 1e-3);
}

TEST(XsensEmulator, LegacyUnitRefusesSetOutputConfigurationLikeMarkIII) {
  Rig rig(quiet("legacy"), mtdata2_setup("quaternion", "float32"));
  rig.cfg.start(0);
  rig.run_to(1000 * kMs);
  ASSERT_TRUE(rig.cfg.failed());
  EXPECT_NE(rig.cfg.error().find("error 4"), std::string::npos) << rig.cfg.error();
}

TEST(XsensEmulator, UnansweredWakeUpStartsMeasuringWithTheStoredSetup) {
  Rig rig(quiet(), legacy_setup());
  rig.run_to(550 * kMs, false);  // boot 0.1 s + window 0.5 s not yet over
  EXPECT_TRUE(rig.data.empty());
  ASSERT_EQ(rig.replies.size(), 1u);
  EXPECT_EQ(rig.replies[0].mid, xs::mid::kWakeUp);
  rig.run_to(1000 * kMs, false);
  EXPECT_EQ(rig.imu.state(), XsensEmulator::State::measurement);
  EXPECT_NEAR(static_cast<double>(rig.data.size()), 40.0, 2.0);  // 100 Hz from 0.6 s
}

TEST(XsensEmulator, SetPeriodSetsTheRateAndRejectsTooShort) {
  XsensEmulator imu(quiet(), 1);
  TruthHistory truth(10);
  truth.push(Truth{});
  imu.power_on(0);
  std::string out;
  imu.poll(200 * kMs, truth, out);  // WakeUp sent
  const auto send = [&](const xs::TxFrame& f) { imu.receive(f.span(), 200 * kMs); };
  send(xs::make_wake_up_ack());
  send(xs::make_set_period(*xs::legacy_period_ticks(10.0)));
  send(xs::make_set_period(100));  // below 225: error 3 (invalid period)
  out.clear();
  imu.poll(200 * kMs, truth, out);
  std::vector<xs::XsensReply> replies;
  xs::XsensParser parser;
  parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()),
              [&](const auto& m) {
                if constexpr (std::is_same_v<std::decay_t<decltype(m)>, xs::XsensReply>) {
                  replies.push_back(m);
                }
              });
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(replies[0].mid, xs::mid::ack(xs::mid::kSetPeriod));
  EXPECT_EQ(replies[1].mid, xs::mid::kError);
  EXPECT_EQ(replies[1].payload[0], 3);
  EXPECT_NEAR(imu.sample_rate_hz(), 10.0, 1e-9);
}

TEST(XsensEmulator, GyroWhiteNoiseMatchesItsDensity) {
  auto p = quiet();
  p.gyro_noise_dps_rthz = 0.05;
  Rig rig(p, legacy_setup());
  rig.cfg.start(0);
  rig.run_to(30000 * kMs);
  ASSERT_GT(rig.data.size(), 2500u);
  double s2 = 0;
  for (const auto& d : rig.data) s2 += d.gyro_radps[2] * d.gyro_radps[2];
  const double sigma_dps = std::sqrt(s2 / static_cast<double>(rig.data.size())) / kDeg;
  EXPECT_NEAR(sigma_dps, 0.05 * std::sqrt(100.0), 0.05 * 0.05 * std::sqrt(100.0));
}

TEST(XsensEmulator, AccelerometerWhiteNoiseMatchesItsDensity) {
  auto p = quiet();
  p.accel_noise_mps2_rthz = 0.01;
  Rig rig(p, legacy_setup());
  rig.cfg.start(0);
  rig.run_to(30000 * kMs);
  ASSERT_GT(rig.data.size(), 2500u);
  double s2 = 0;
  for (const auto& d : rig.data) s2 += d.accel_mps2[0] * d.accel_mps2[0];
  const double sigma = std::sqrt(s2 / static_cast<double>(rig.data.size()));
  EXPECT_NEAR(sigma, 0.01 * std::sqrt(100.0), 0.05 * 0.01 * std::sqrt(100.0));
}

TEST(XsensEmulator, GyroBiasWalksAsConfigured) {
  auto p = quiet();
  p.gyro_bias_walk_dps_rts = 0.01;
  double s2 = 0;
  const int runs = 40;
  for (int seed = 1; seed <= runs; ++seed) {
    Rig rig(p, legacy_setup(), static_cast<std::uint64_t>(seed));
    rig.step_ns = 10 * kMs;
    rig.run_to(25000 * kMs, false);  // 25 s of samples, no host needed
    const double b = rig.imu.gyro_bias_radps()[2] / kDeg;
    s2 += b * b;
  }
  // Spread after ~24.4 s of measuring (boot 0.1 s + wake-up window 0.5 s first):
  // 0.01 * sqrt(24.4) deg/s; 40 runs give ~11 % sampling error.
  EXPECT_NEAR(std::sqrt(s2 / runs), 0.01 * std::sqrt(24.4), 0.3 * 0.01 * std::sqrt(24.4));
}

// The paper: IMU heading mean deviation of 2.6 deg over a trip.
TEST(XsensEmulator, HeadingWanderHasThePapersMeanDeviation) {
  auto p = quiet();
  p.heading_wander_sigma_deg = 3.26;
  double total = 0;
  int n = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    Rig rig(p, legacy_setup(), static_cast<std::uint64_t>(seed));
    rig.step_ns = 10 * kMs;
    rig.run_to(600000 * kMs, false);  // 10 minutes
    for (std::size_t i = 0; i < rig.data.size(); i += 10) {
      const auto& d = rig.data[i];
      const double yaw = std::atan2(d.R_LS[3], d.R_LS[0]) / kDeg;  // compass, truth = 90
      total += std::abs(std::remainder(yaw - 90.0, 360.0));
      ++n;
    }
  }
  std::printf("IMU heading mean deviation: %.2f deg\n", total / n);
  EXPECT_NEAR(total / n, 2.6, 0.5);
}

}  // namespace
}  // namespace fsae::sim
