#pragma once
// The original low-level Arduino (Low_Level_Code.ino, research/original-system.md §2.4) as a
// pure model: command bytes in, ACK/ER/status lines out, actuator targets for the vehicle.
// Time is passed in; the firmware's main loop runs every loop_period_s of simulated time.
//
// Behaviours kept from the original, each tested in tests/sim/lowlevel_firmware_test.cpp:
// - Parser: letters A B S R start a command; for S a '-' sets the sign; up to 5 digits are
//   kept, other characters ignored; '\n' ends it (atoi). More than 5 digits: ER0, ignored.
//   Every parsed command is echoed as "ACK<letter><value>". While a line is incomplete the
//   loop busy-waits on it (nothing else runs), so a stalled line trips the watchdog.
// - Command timeout: no new command for more than 500 ms, once the first has arrived: ER5
//   and the emergency brake. AVR watchdog (~250 ms without a loop): ER2 and the brake.
// - Emergency brake: latched; throttle off, brake servo full, ER1 once; B and A ignored,
//   steering keeps working. R does nothing unless reset_clears_emergency (the original's
//   reset handler is commented out, so only a power cycle clears it).
// - Brake servo: B0 off (2020 us), B1..255 from 2000 to 1950 us; any brake zeroes the throttle.
//   On for more than 8 s: ER3; released and held off 1 s, then re-applied by the next B
//   command; in an emergency it is re-applied at once (stays on).
// - Throttle: A0..255 -> PWM 72..220; a non-zero A releases the brake.
// - Steering: -128..127 -> hall counts 137..509..881 (piecewise linear); a PI loop
//   (Kp 5, Ki 0.05) with a 3/10-count hysteresis gives the reported PWM; sensor readings
//   outside 20..1010 for 6 loops: ER6; driver fault flags low for 3 checks 150 ms apart: ER4;
//   both latch the emergency brake.
// - A status block every status_period_s; "Finished booting" at power-up, with the steering
//   target set to the current position.

#include <cstdint>
#include <span>
#include <string>

#include "config/params.hpp"

namespace fsae::sim {

struct LowLevelFirmwareParams {
  double command_timeout_s;     // 0.5 in the firmware (its comment says 300 ms)
  double watchdog_s;            // AVR watchdog, ~0.25 s
  double loop_period_s;         // main loop period
  double status_period_s;       // status block period
  double servo_max_on_s;        // servo protection: 8 s on ...
  double servo_rest_s;          // ... then 1 s off
  double boot_s;                // power-up to "Finished booting"
  bool reset_clears_emergency;  // R0 clears the latch (a firmware with the handler compiled in)
};

const config::Section<LowLevelFirmwareParams>& lowlevel_firmware_section();

// Firmware constants (Low_Level_Code.ino), kept here so the tests can state them again.
namespace firmware {
inline constexpr int kServoOffUs = 2020;
inline constexpr int kServoSlightUs = 2000;
inline constexpr int kServoFullUs = 1950;
inline constexpr int kThrottleOffPwm = 72;
inline constexpr int kThrottleFullPwm = 220;
inline constexpr int kSteerMinCounts = 137;
inline constexpr int kSteerZeroCounts = 509;
inline constexpr int kSteerMaxCounts = 881;
}  // namespace firmware

struct LowLevelOutputs {
  double steer_target_rad = 0;  // + left
  double throttle_frac = 0;
  double brake_frac = 0;
};

class LowLevelFirmware {
 public:
  LowLevelFirmware(const LowLevelFirmwareParams& params, double steer_lock_rad);

  // Power-up (or the reset a USB port open causes): every latch cleared.
  void power_on(std::int64_t now_ns, double steer_rad);

  // Bytes from the host, arriving at now_ns.
  void receive(std::span<const std::uint8_t> bytes, std::int64_t now_ns);

  // Runs every loop due by now_ns with the measured steering angle; appends output lines.
  void run_until(std::int64_t now_ns, double steer_rad, std::string& out);

  // Fault injection.
  void set_steering_sensor_fault(bool on) { sensor_fault_ = on; }
  void set_steering_driver_fault(bool on) { driver_fault_ = on; }

  [[nodiscard]] LowLevelOutputs outputs() const;
  [[nodiscard]] bool emergency_brake() const { return ebrake_; }
  [[nodiscard]] int servo_us() const { return servo_us_; }
  [[nodiscard]] int throttle_pwm() const { return throttle_pwm_; }
  [[nodiscard]] int steer_target_counts() const { return steer_target_; }
  [[nodiscard]] int steer_pwm() const { return steer_pwm_; }
  [[nodiscard]] bool booted() const { return booted_; }

  // Hall counts for a road-wheel angle, and the command's target counts (firmware mapping).
  [[nodiscard]] int counts_for_angle(double steer_rad) const;
  [[nodiscard]] static int counts_for_command(int steer_cmd);

 private:
  void loop(std::int64_t now_ns, double steer_rad, std::string& out);
  void execute(char letter, long value, std::int64_t now_ns, std::string& out);
  void engage_emergency(int code, std::string& out);
  void apply_brake(int level, std::int64_t now_ns);
  void release_brake();
  void status(std::string& out) const;

  LowLevelFirmwareParams p_;
  double lock_rad_;
  std::int64_t loop_ns_;
  std::int64_t next_loop_ns_ = 0;
  std::int64_t boot_at_ns_ = 0;
  bool booted_ = false;
  bool powered_ = false;
  // Parser: the bytes received but not yet consumed, with the arrival of the oldest.
  std::string input_;
  std::int64_t input_since_ns_ = 0;
  std::int64_t last_loop_end_ns_ = 0;
  bool first_command_ = false;
  std::int64_t last_command_ns_ = 0;
  std::int64_t next_status_ns_ = 0;
  // Actuators.
  bool ebrake_ = false;
  int servo_us_ = firmware::kServoOffUs;
  bool servo_on_ = false;
  std::int64_t servo_on_since_ns_ = 0;
  std::int64_t servo_rest_until_ns_ = 0;
  int throttle_pwm_ = firmware::kThrottleOffPwm;
  int steer_target_ = firmware::kSteerZeroCounts;
  int steer_value_ = firmware::kSteerZeroCounts;
  int steer_pwm_ = 0;
  double steer_integral_ = 0;
  double last_error_ = 0;
  bool steer_motor_running_ = false;
  bool sensor_fault_ = false;
  int sensor_bad_loops_ = 0;
  bool driver_fault_ = false;
  int driver_fault_checks_ = 0;
  std::int64_t next_driver_check_ns_ = 0;
};

}  // namespace fsae::sim
