#include "sim/devices/lowlevel_firmware.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fsae::sim {
namespace {

constexpr int kCountsPerSide = firmware::kSteerZeroCounts - firmware::kSteerMinCounts;  // 372
constexpr double kKp = 5.0;   // firmware PI gains
constexpr double kKi = 0.05;  // on the mean of the last two errors times dt in ms
constexpr int kPwmLimit = 245;
constexpr int kStopWithinCounts = 3;    // hysteresis: stop inside 3 counts ...
constexpr int kStartBeyondCounts = 10;  // ... restart beyond 10
constexpr int kSensorLow = 20, kSensorHigh = 1010;
constexpr int kSensorBadLoops = 6;
constexpr std::int64_t kDriverCheckNs = 150'000'000;
constexpr int kDriverFaultChecks = 3;
constexpr std::size_t kMaxDigits = 5;

std::int64_t ns(double s) {
  return static_cast<std::int64_t>(std::llround(s * 1e9));
}

void line(std::string& out, const char* text) {
  out += text;
  out += "\r\n";
}

}  // namespace

const config::Section<LowLevelFirmwareParams>& lowlevel_firmware_section() {
  using P = LowLevelFirmwareParams;
  using config::flag;
  using config::real;
  static const config::Section<P> section{
      "lowlevel",
      {
          real("command_timeout_s", &P::command_timeout_s, "s", 0.05, 10, 0.5,
               "No new command for longer than this latches the emergency brake (ER5)"),
          real("watchdog_s", &P::watchdog_s, "s", 0.015, 8, 0.25,
               "AVR watchdog: a loop stalled this long latches the emergency brake (ER2)"),
          real("loop_period_s", &P::loop_period_s, "s", 0.001, 0.05, 0.005, "Main loop period"),
          real("status_period_s", &P::status_period_s, "s", 0.1, 10, 1.0,
               "Status block period (research notes: every 1 s)"),
          real("servo_max_on_s", &P::servo_max_on_s, "s", 0.5, 60, 8.0,
               "Brake servo protection: longest continuous on-time (ER3)"),
          real("servo_rest_s", &P::servo_rest_s, "s", 0.1, 10, 1.0,
               "Brake servo protection: off-time after a release"),
          real("boot_s", &P::boot_s, "s", 0, 5, 0.5,
               "Power-up (USB open) to 'Finished booting'; bytes before it are lost"),
          flag("reset_clears_emergency", &P::reset_clears_emergency, false,
               "R clears the latched emergency brake (the original's handler is commented out)"),
      }};
  return section;
}

LowLevelFirmware::LowLevelFirmware(const LowLevelFirmwareParams& params, double steer_lock_rad)
    : p_(params), lock_rad_(steer_lock_rad), loop_ns_(ns(params.loop_period_s)) {}

int LowLevelFirmware::counts_for_command(int steer_cmd) {
  const int c = std::clamp(steer_cmd, -128, 127);
  const int span = c < 0 ? 128 : 127;
  return firmware::kSteerZeroCounts + c * kCountsPerSide / span;
}

// Negative commands steer left; left is + in the vehicle frame, so counts fall as angle rises.
int LowLevelFirmware::counts_for_angle(double steer_rad) const {
  return firmware::kSteerZeroCounts -
         static_cast<int>(std::lround(steer_rad / lock_rad_ * kCountsPerSide));
}

LowLevelOutputs LowLevelFirmware::outputs() const {
  LowLevelOutputs o;
  if (!powered_) return o;
  o.steer_target_rad =
      -static_cast<double>(steer_target_ - firmware::kSteerZeroCounts) / kCountsPerSide * lock_rad_;
  o.throttle_frac = static_cast<double>(throttle_pwm_ - firmware::kThrottleOffPwm) /
                    (firmware::kThrottleFullPwm - firmware::kThrottleOffPwm);
  // 2000 us ("slight") is where the pads touch; 1950 us is full braking.
  o.brake_frac = std::clamp(static_cast<double>(firmware::kServoSlightUs - servo_us_) /
                                (firmware::kServoSlightUs - firmware::kServoFullUs),
                            0.0, 1.0);
  return o;
}

void LowLevelFirmware::power_on(std::int64_t now_ns, double steer_rad) {
  const auto params = p_;
  const double lock = lock_rad_;
  *this = LowLevelFirmware(params, lock);
  powered_ = true;
  boot_at_ns_ = now_ns + ns(p_.boot_s);
  next_loop_ns_ = boot_at_ns_;
  last_loop_end_ns_ = boot_at_ns_;
  steer_target_ = steer_value_ = counts_for_angle(steer_rad);  // no jump at power-up
}

void LowLevelFirmware::receive(std::span<const std::uint8_t> bytes, std::int64_t now_ns) {
  if (!powered_ || now_ns < boot_at_ns_) return;  // the bootloader swallows them
  if (input_.empty()) input_since_ns_ = now_ns;
  input_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

void LowLevelFirmware::run_until(std::int64_t now_ns, double steer_rad, std::string& out) {
  if (!powered_) return;
  while (next_loop_ns_ <= now_ns) {
    loop(next_loop_ns_, steer_rad, out);
    next_loop_ns_ += loop_ns_;
  }
}

void LowLevelFirmware::engage_emergency(int code, std::string& out) {
  if (code >= 0) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "ER%d", code);
    line(out, buf);
  }
  if (ebrake_) return;
  ebrake_ = true;
  throttle_pwm_ = firmware::kThrottleOffPwm;
  servo_us_ = firmware::kServoFullUs;
  if (!servo_on_) servo_on_since_ns_ = last_loop_end_ns_;
  servo_on_ = true;
  servo_rest_until_ns_ = 0;
  line(out, "ER1");
}

void LowLevelFirmware::apply_brake(int level, std::int64_t now_ns) {
  if (now_ns < servo_rest_until_ns_) return;  // servo protection: resting
  servo_us_ = firmware::kServoSlightUs -
              (level - 1) * (firmware::kServoSlightUs - firmware::kServoFullUs) / 254;
  if (!servo_on_) servo_on_since_ns_ = now_ns;
  servo_on_ = true;
  throttle_pwm_ = firmware::kThrottleOffPwm;  // any brake turns the throttle off
}

void LowLevelFirmware::release_brake() {
  servo_us_ = firmware::kServoOffUs;
  servo_on_ = false;
}

void LowLevelFirmware::execute(char letter, long value, std::int64_t now_ns, std::string& out) {
  char ack[16];
  std::snprintf(ack, sizeof ack, "ACK%c%ld", letter, value);
  line(out, ack);
  first_command_ = true;
  last_command_ns_ = now_ns;
  const int v = static_cast<int>(std::clamp<long>(value, -100000, 100000));
  switch (letter) {
    case 'S':
      steer_target_ = counts_for_command(v);
      break;
    case 'B':
      if (ebrake_) break;
      if (v <= 0) {
        release_brake();
      } else {
        apply_brake(std::min(v, 255), now_ns);
      }
      break;
    case 'A':
      if (ebrake_) break;
      if (v > 0) release_brake();  // a non-zero throttle releases the brake
      throttle_pwm_ =
          firmware::kThrottleOffPwm +
          std::clamp(v, 0, 255) * (firmware::kThrottleFullPwm - firmware::kThrottleOffPwm) / 255;
      if (servo_on_) throttle_pwm_ = firmware::kThrottleOffPwm;
      break;
    case 'R':
      if (p_.reset_clears_emergency && ebrake_) {
        ebrake_ = false;
        release_brake();
      }
      break;
    default:
      break;
  }
}

void LowLevelFirmware::loop(std::int64_t now_ns, double steer_rad, std::string& out) {
  if (!booted_) {
    booted_ = true;
    line(out, "Finished booting");
    next_status_ns_ = now_ns + ns(p_.status_period_s);
    next_driver_check_ns_ = now_ns + kDriverCheckNs;
  }
  // Parse every complete command. A command letter with no '\n' yet is a busy-wait: the loop
  // stops here until the line completes or the watchdog fires.
  while (!input_.empty()) {
    const auto start = input_.find_first_of("ABSR");
    if (start == std::string::npos) {
      input_.clear();
      break;
    }
    const auto end = input_.find('\n', start);
    if (end == std::string::npos) {
      input_.erase(0, start);
      if (now_ns - std::max(input_since_ns_, last_loop_end_ns_) > ns(p_.watchdog_s)) {
        input_.clear();  // the watchdog breaks the wait and the partial command is lost
        engage_emergency(2, out);
        last_loop_end_ns_ = now_ns;
      }
      return;
    }
    const char letter = input_[start];
    bool negative = false;
    std::size_t digits = 0;
    long value = 0;
    for (std::size_t i = start + 1; i < end; ++i) {
      const char c = input_[i];
      if (c == '-' && letter == 'S' && digits == 0) negative = true;
      if (c >= '0' && c <= '9') {
        if (++digits <= kMaxDigits) value = value * 10 + (c - '0');
      }
    }
    input_.erase(0, end + 1);
    input_since_ns_ = now_ns;
    if (digits > kMaxDigits) {
      line(out, "ER0");
      continue;
    }
    execute(letter, negative ? -value : value, now_ns, out);
  }
  last_loop_end_ns_ = now_ns;

  if (first_command_ && now_ns - last_command_ns_ > ns(p_.command_timeout_s) && !ebrake_) {
    engage_emergency(5, out);
  }

  // Servo protection: a brake held too long is released and rested.
  if (servo_on_ && now_ns - servo_on_since_ns_ > ns(p_.servo_max_on_s)) {
    line(out, "ER3");
    if (ebrake_) {
      servo_on_since_ns_ = now_ns;  // in an emergency it goes straight back on
    } else {
      release_brake();
      servo_rest_until_ns_ = now_ns + ns(p_.servo_rest_s);
    }
  }

  // Steering position loop.
  steer_value_ = sensor_fault_ ? 0 : counts_for_angle(steer_rad);
  if (steer_value_ < kSensorLow || steer_value_ > kSensorHigh) {
    if (++sensor_bad_loops_ == kSensorBadLoops) engage_emergency(6, out);
  } else {
    sensor_bad_loops_ = 0;
  }
  const double error = steer_target_ - steer_value_;
  if (steer_motor_running_ && std::abs(error) <= kStopWithinCounts) steer_motor_running_ = false;
  if (!steer_motor_running_ && std::abs(error) > kStartBeyondCounts) steer_motor_running_ = true;
  if (steer_motor_running_) {
    steer_integral_ += 0.5 * (error + last_error_) * p_.loop_period_s * 1000.0;
    const double pwm = kKp * error + kKi * steer_integral_;
    steer_pwm_ = static_cast<int>(std::clamp(pwm, -double(kPwmLimit), double(kPwmLimit)));
  } else {
    steer_integral_ = 0;
    steer_pwm_ = 0;
  }
  last_error_ = error;

  if (now_ns >= next_driver_check_ns_) {
    next_driver_check_ns_ += kDriverCheckNs;
    if (driver_fault_) {
      line(out, "ENA: 0  ENB: 0");
      if (++driver_fault_checks_ == kDriverFaultChecks) engage_emergency(4, out);
    } else {
      driver_fault_checks_ = 0;
    }
  }

  if (now_ns >= next_status_ns_) {
    next_status_ns_ += ns(p_.status_period_s);
    status(out);
  }
}

void LowLevelFirmware::status(std::string& out) const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "Servo value: %d.  Accelerate value: %d.  Servo on: %d", servo_us_,
                throttle_pwm_, servo_on_ ? 1 : 0);
  line(out, buf);
  std::snprintf(buf, sizeof buf, "Steer target: %d.  Steer value: %d.  Steering PWM: %d.",
                steer_target_, steer_value_, steer_pwm_);
  line(out, buf);
  std::snprintf(buf, sizeof buf, "Emergency brake: %d", ebrake_ ? 1 : 0);
  line(out, buf);
  line(out, "");
}

}  // namespace fsae::sim
