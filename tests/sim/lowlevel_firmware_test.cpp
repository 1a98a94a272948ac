// The Arduino emulator against each firmware behaviour in research/original-system.md §2.4.
// Commands come from our encoder where it can express them; every reply is decoded by our
// low-level parser. Limits are written again here, independently of the emulator.
#include "sim/devices/lowlevel_firmware.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "drivers/lowlevel/lowlevel_parser.hpp"

namespace fsae::sim {
namespace {

namespace ll = drivers::lowlevel;
constexpr std::int64_t kMs = 1'000'000;
constexpr double kLock = 0.42;

struct Rig {
  explicit Rig(LowLevelFirmwareParams params = lowlevel_firmware_section().defaults())
      : fw(params, kLock) {
    fw.power_on(0, steer_rad);
  }

  void run_to(std::int64_t t_ns) {
    while (now_ns < t_ns) {
      now_ns += kMs;
      std::string out;
      fw.run_until(now_ns, steer_rad, out);
      parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()),
                  [&](const auto& m) {
                    using T = std::decay_t<decltype(m)>;
                    if constexpr (std::is_same_v<T, ll::Ack>) acks.push_back(m);
                    if constexpr (std::is_same_v<T, ll::ErrorReport>) {
                      errors.push_back(static_cast<int>(m.code));
                      error_times.push_back(now_ns);
                    }
                    if constexpr (std::is_same_v<T, ll::Booted>) ++boots;
                    if constexpr (std::is_same_v<T, ll::Status>) statuses.push_back(m);
                    if constexpr (std::is_same_v<T, ll::ParseError>) ++parse_errors;
                  });
    }
  }
  void send(std::string_view bytes) {
    fw.receive(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
               now_ns);
  }
  void send_frame(int steer, int throttle, int brake) {
    char buf[ll::kMaxFrameBytes];
    const auto r = ll::encode_frame({steer, throttle, brake}, buf);
    ASSERT_TRUE(r.ok());
    send(std::string_view(buf, r.size));
  }
  // Sends a frame every 50 ms (the host's rate) until t_ns.
  void drive_to(std::int64_t t_ns, int steer, int throttle, int brake) {
    while (now_ns < t_ns) {
      send_frame(steer, throttle, brake);
      run_to(std::min(t_ns, now_ns + 50 * kMs));
    }
  }
  int count(int code) const {
    return static_cast<int>(std::count(errors.begin(), errors.end(), code));
  }

  double steer_rad = 0;
  LowLevelFirmware fw;
  ll::Parser parser;
  std::int64_t now_ns = 0;
  std::vector<ll::Ack> acks;
  std::vector<int> errors;
  std::vector<std::int64_t> error_times;
  std::vector<ll::Status> statuses;
  int boots = 0;
  int parse_errors = 0;
};

TEST(LowLevelFirmware, BootsAndHoldsTheCurrentSteeringPosition) {
  Rig rig;
  rig.steer_rad = 0.21;  // half lock left
  rig.fw.power_on(0, rig.steer_rad);
  rig.run_to(400 * kMs);
  EXPECT_EQ(rig.boots, 0);
  rig.run_to(1600 * kMs);
  EXPECT_EQ(rig.boots, 1);
  ASSERT_EQ(rig.statuses.size(), 1u);
  EXPECT_EQ(rig.statuses[0].steer_target_counts, 509 - 186);
  EXPECT_EQ(rig.statuses[0].steer_position_counts, 509 - 186);
  EXPECT_NEAR(rig.fw.outputs().steer_target_rad, 0.21, 1e-9);
  EXPECT_EQ(rig.parse_errors, 0);
}

TEST(LowLevelFirmware, BytesBeforeBootAreLost) {
  Rig rig;
  rig.send("S-100\n");
  rig.run_to(1000 * kMs);
  EXPECT_TRUE(rig.acks.empty());
}

TEST(LowLevelFirmware, EchoesEveryCommandAndDrivesTheActuators) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.send_frame(-45, 100, 0);
  rig.run_to(610 * kMs);
  ASSERT_EQ(rig.acks.size(), 3u);
  EXPECT_EQ(rig.acks[0].command, ll::Command::steer);
  EXPECT_EQ(rig.acks[0].value, -45);
  EXPECT_EQ(rig.acks[1].command, ll::Command::brake);
  EXPECT_EQ(rig.acks[1].value, 0);
  EXPECT_EQ(rig.acks[2].command, ll::Command::accelerate);
  EXPECT_EQ(rig.acks[2].value, 100);
  EXPECT_EQ(rig.fw.throttle_pwm(), 72 + 100 * 148 / 255);
  EXPECT_EQ(rig.fw.steer_target_counts(), 509 - 45 * 372 / 128);
  EXPECT_GT(rig.fw.outputs().steer_target_rad, 0.0);  // negative command = left = +
}

TEST(LowLevelFirmware, SteeringCommandMapsPiecewiseOntoTheHallRange) {
  EXPECT_EQ(LowLevelFirmware::counts_for_command(-128), 137);
  EXPECT_EQ(LowLevelFirmware::counts_for_command(0), 509);
  EXPECT_EQ(LowLevelFirmware::counts_for_command(127), 881);
  EXPECT_EQ(LowLevelFirmware::counts_for_command(-1000), 137);  // constrain()
}

TEST(LowLevelFirmware, MoreThanFiveDigitsIsEr0AndIgnored) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.send("S123456\nS12345\n");
  rig.run_to(610 * kMs);
  EXPECT_EQ(rig.count(0), 1);
  ASSERT_EQ(rig.acks.size(), 1u);
  EXPECT_EQ(rig.acks[0].value, 12345);
}

TEST(LowLevelFirmware, BareResetSwallowsTheNextSteeringLine) {
  // The original host sent "R" with no newline; the parser folds the next line into it.
  Rig rig;
  rig.run_to(600 * kMs);
  rig.send("R");
  rig.send("S-45\n");
  rig.run_to(610 * kMs);
  ASSERT_EQ(rig.acks.size(), 1u);
  EXPECT_EQ(rig.acks[0].command, ll::Command::reset);
  EXPECT_EQ(rig.acks[0].value, 45);
  EXPECT_EQ(rig.fw.steer_target_counts(), 509);
}

TEST(LowLevelFirmware, CommandTimeoutBoundaryLatchesTheEmergencyBrake) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.drive_to(2000 * kMs, 0, 200, 0);
  const std::int64_t last = 1950 * kMs;  // the last frame was sent then
  EXPECT_TRUE(rig.errors.empty());
  rig.run_to(last + 495 * kMs);  // just under 500 ms: still fine
  EXPECT_TRUE(rig.errors.empty());
  EXPECT_FALSE(rig.fw.emergency_brake());
  rig.run_to(last + 510 * kMs);  // just over (one 5 ms loop later)
  ASSERT_EQ(rig.errors.size(), 2u);
  EXPECT_EQ(rig.errors[0], 5);
  EXPECT_EQ(rig.errors[1], 1);
  EXPECT_TRUE(rig.fw.emergency_brake());
  EXPECT_EQ(rig.fw.outputs().throttle_frac, 0.0);
  EXPECT_EQ(rig.fw.outputs().brake_frac, 1.0);
}

TEST(LowLevelFirmware, TimeoutIsArmedOnlyByTheFirstCommand) {
  Rig rig;
  rig.run_to(5000 * kMs);
  EXPECT_TRUE(rig.errors.empty());
}

TEST(LowLevelFirmware, EmergencyBrakeLatchesIgnoresPedalsKeepsSteering) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.send_frame(0, 0, 0);
  rig.run_to(1200 * kMs);  // timed out
  ASSERT_TRUE(rig.fw.emergency_brake());
  rig.drive_to(3000 * kMs, 100, 255, 0);
  EXPECT_TRUE(rig.fw.emergency_brake());
  EXPECT_EQ(rig.fw.throttle_pwm(), 72);
  EXPECT_EQ(rig.fw.servo_us(), 1950);
  EXPECT_EQ(rig.fw.steer_target_counts(), 509 + 100 * 372 / 127);
  EXPECT_EQ(rig.count(1), 1);  // ER1 only once
  char reset[8];
  const auto r = ll::encode_reset(reset);
  rig.send(std::string_view(reset, r.size));
  rig.run_to(3010 * kMs);
  EXPECT_TRUE(rig.fw.emergency_brake());  // the original's R handler is commented out
  ASSERT_FALSE(rig.statuses.empty());
  EXPECT_TRUE(rig.statuses.back().emergency_brake);
}

TEST(LowLevelFirmware, ResetClearsTheLatchWhenTheHandlerIsCompiledIn) {
  auto p = lowlevel_firmware_section().defaults();
  p.reset_clears_emergency = true;
  Rig rig(p);
  rig.run_to(600 * kMs);
  rig.send_frame(0, 0, 0);
  rig.run_to(1200 * kMs);
  ASSERT_TRUE(rig.fw.emergency_brake());
  char reset[8];
  const auto r = ll::encode_reset(reset);
  rig.send(std::string_view(reset, r.size));
  rig.run_to(1210 * kMs);
  EXPECT_FALSE(rig.fw.emergency_brake());
  EXPECT_EQ(rig.fw.servo_us(), 2020);
}

TEST(LowLevelFirmware, StalledLineTripsTheWatchdog) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.send_frame(0, 0, 0);
  rig.run_to(650 * kMs);
  rig.send("S-1");  // no newline: the loop busy-waits
  rig.run_to(650 * kMs + 240 * kMs);
  EXPECT_TRUE(rig.errors.empty());
  rig.run_to(650 * kMs + 260 * kMs);
  ASSERT_EQ(rig.errors.size(), 2u);
  EXPECT_EQ(rig.errors[0], 2);
  EXPECT_EQ(rig.errors[1], 1);
}

TEST(LowLevelFirmware, BrakeMapsOntoTheServoAndCutsThrottle) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.drive_to(700 * kMs, 0, 200, 0);
  EXPECT_EQ(rig.fw.servo_us(), 2020);
  rig.send("B1\n");
  rig.run_to(710 * kMs);
  EXPECT_EQ(rig.fw.servo_us(), 2000);
  EXPECT_EQ(rig.fw.throttle_pwm(), 72);  // any brake turns the throttle off
  rig.send("B255\n");
  rig.run_to(720 * kMs);
  EXPECT_EQ(rig.fw.servo_us(), 1950);
  EXPECT_EQ(rig.fw.outputs().brake_frac, 1.0);
  rig.send("A50\n");  // a non-zero throttle releases the brake
  rig.run_to(730 * kMs);
  EXPECT_EQ(rig.fw.servo_us(), 2020);
  EXPECT_EQ(rig.fw.throttle_pwm(), 72 + 50 * 148 / 255);
}

TEST(LowLevelFirmware, HeldBrakeCyclesEightSecondsOnOneOff) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.drive_to(650 * kMs, 0, 0, 200);
  const std::int64_t on_at = 600 * kMs + 5 * kMs;  // applied by the first loop after 600 ms
  rig.drive_to(on_at + 7990 * kMs, 0, 0, 200);
  EXPECT_EQ(rig.count(3), 0);
  rig.drive_to(on_at + 8050 * kMs, 0, 0, 200);
  EXPECT_EQ(rig.count(3), 1);
  rig.drive_to(on_at + 8900 * kMs, 0, 0, 200);
  EXPECT_EQ(rig.fw.servo_us(), 2020);  // resting: B commands ignored
  rig.drive_to(on_at + 9200 * kMs, 0, 0, 200);
  EXPECT_LT(rig.fw.servo_us(), 2000);  // the next B after the rest re-applies it
}

TEST(LowLevelFirmware, EmergencyBrakeStaysOnThroughServoProtection) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.send_frame(0, 0, 0);
  rig.run_to(12000 * kMs);
  EXPECT_GE(rig.count(3), 1);
  EXPECT_EQ(rig.fw.servo_us(), 1950);
}

TEST(LowLevelFirmware, SteeringSensorOutOfRangeForSixLoopsIsEr6) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.fw.set_steering_sensor_fault(true);
  rig.run_to(600 * kMs + 5 * 5 * kMs);  // five 5 ms loops
  EXPECT_EQ(rig.count(6), 0);
  rig.run_to(600 * kMs + 6 * 5 * kMs);
  EXPECT_EQ(rig.count(6), 1);
  EXPECT_TRUE(rig.fw.emergency_brake());
}

TEST(LowLevelFirmware, SteeringDriverFaultOnThreeChecksIsEr4) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.fw.set_steering_driver_fault(true);
  rig.run_to(850 * kMs);  // at most two 150 ms checks so far
  EXPECT_EQ(rig.count(4), 0);
  rig.run_to(1100 * kMs);
  EXPECT_EQ(rig.count(4), 1);
  EXPECT_TRUE(rig.fw.emergency_brake());
}

TEST(LowLevelFirmware, StatusBlockEverySecondDecodes) {
  Rig rig;
  rig.run_to(600 * kMs);
  rig.drive_to(3600 * kMs, 64, 30, 0);
  ASSERT_EQ(rig.statuses.size(), 3u);
  const auto& s = rig.statuses.back();
  EXPECT_EQ(s.present & ll::field_brake_servo, ll::field_brake_servo);
  EXPECT_EQ(s.brake_servo_us, 2020);
  EXPECT_EQ(s.throttle_pwm, 72 + 30 * 148 / 255);
  EXPECT_EQ(s.steer_target_counts, 509 + 64 * 372 / 127);
  EXPECT_EQ(s.steer_position_counts, 509);  // the test holds the wheel at centre
  EXPECT_GT(s.steer_pwm, 0);
  EXPECT_LE(s.steer_pwm, 245);
  EXPECT_FALSE(s.emergency_brake);
}

TEST(LowLevelFirmware, SteeringLoopStopsInsideItsHysteresis) {
  Rig rig;
  const auto wheel_at = [&](int counts_right) {  // the wheel this many counts right of centre
    rig.steer_rad = -static_cast<double>(counts_right) / 372.0 * kLock;
  };
  rig.run_to(600 * kMs);
  rig.send("S5\n");  // target 509 + 14 counts
  rig.run_to(620 * kMs);
  EXPECT_GT(rig.fw.steer_pwm(), 0);  // 14 off: beyond the 10-count restart threshold
  wheel_at(10);
  rig.run_to(640 * kMs);
  EXPECT_GT(rig.fw.steer_pwm(), 0);  // 4 off: still running (stops only within 3)
  wheel_at(11);
  rig.run_to(660 * kMs);
  EXPECT_EQ(rig.fw.steer_pwm(), 0);  // 3 off: stopped
  wheel_at(4);
  rig.run_to(680 * kMs);
  EXPECT_EQ(rig.fw.steer_pwm(), 0);  // 10 off: inside the band, stays stopped
  wheel_at(3);
  rig.run_to(700 * kMs);
  EXPECT_GT(rig.fw.steer_pwm(), 0);  // 11 off: restarts
}

}  // namespace
}  // namespace fsae::sim
