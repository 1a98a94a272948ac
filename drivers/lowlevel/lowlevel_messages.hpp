#pragma once
// Messages of the original car's Arduino low-level link (research/original-system.md §2.4):
// what the Arduino prints back to the host. All trivially copyable, so they travel in
// SpscRings; rx_time_ns is left 0 by the parser and stamped by the reader thread.

#include <array>
#include <cstdint>
#include <type_traits>

#include "drivers/parse_error.hpp"

namespace fsae::drivers::lowlevel {

// Longest line the parser keeps, without its "\r\n". The longest line the firmware prints is
// the second status line, "Steer target: 881.  Steer value: 881.  Steering PWM: -245." (58
// characters); 96 leaves room for wider numbers and a wheel-speed line.
inline constexpr std::size_t kMaxLineBytes = 96;

// The command letters of the link, as the firmware's parser accepts them.
enum class Command : char { steer = 'S', brake = 'B', accelerate = 'A', reset = 'R' };

// "ACK<letter><value>": the firmware echoes every command line it parsed.
struct Ack {
  std::int64_t rx_time_ns = 0;
  Command command = Command::steer;
  std::int32_t value = 0;  // the value as received, before the firmware clamps it
};

// "ER0".."ER6", the firmware's error codes (the list at the top of Low_Level_Code.ino).
enum class ErrorCode : std::uint8_t {
  command_too_long = 0,        // ER0: more than 5 digits; that command was ignored
  emergency_brake_active = 1,  // ER1: the emergency brake is now latched (sent once)
  watchdog = 2,                // ER2: the AVR watchdog fired; emergency brake engaged
  brake_servo_timeout = 3,     // ER3: brake servo on for more than 8 s, released for 1 s
  steering_driver_fault = 4,   // ER4: the steering H-bridge reports a fault; emergency brake
  command_timeout = 5,         // ER5: no new command within the timeout; emergency brake
  steering_sensor_range = 6,   // ER6: steering sensor reading impossible; emergency brake
};
inline constexpr int kErrorCodeCount = 7;

// "no new command within the timeout" etc.: one fixed sentence per code.
[[nodiscard]] const char* meaning(ErrorCode code) noexcept;

struct ErrorReport {
  std::int64_t rx_time_ns = 0;
  ErrorCode code = ErrorCode::command_too_long;
};

// "Finished booting": the Arduino (re)started. Opening its USB port resets it.
struct Booted {
  std::int64_t rx_time_ns = 0;
};

// One status block. The firmware prints it every second (original-system.md §2.4) as three lines
// and a blank line:
//   "Servo value: 2010.  Accelerate value: 50.  Servo on: 0"
//   "Steer target: 509.  Steer value: 509.  Steering PWM: 0."
//   "Emergency brake: 0"
// (later firmware adds wheel speeds, printed as 0). All values are raw device units.
enum StatusField : std::uint32_t {
  field_brake_servo = 1U << 0,
  field_throttle_pwm = 1U << 1,
  field_brake_servo_on = 1U << 2,
  field_steer_target = 1U << 3,
  field_steer_position = 1U << 4,
  field_steer_pwm = 1U << 5,
  field_emergency_brake = 1U << 6,
  field_wheel_speed_front = 1U << 7,
  field_wheel_speed_rear = 1U << 8,
};

struct Status {
  std::int64_t rx_time_ns = 0;
  std::uint32_t present = 0;               // StatusField bits of the fields that were printed
  std::int32_t brake_servo_us = 0;         // "Servo value": servo pulse width written, us
  std::int32_t throttle_pwm = 0;           // "Accelerate value": Timer2 duty written, 0..255
  bool brake_servo_on = false;             // "Servo on"
  std::int32_t steer_target_counts = 0;    // "Steer target": hall-sensor counts (137..881)
  std::int32_t steer_position_counts = 0;  // "Steer value": hall-sensor counts, mirrored
  std::int32_t steer_pwm = 0;              // "Steering PWM": signed PI output, -245..245
  bool emergency_brake = false;            // "Emergency brake": latched e-brake
  double wheel_speed_front_raw = 0;        // wheel speeds as printed (the firmware prints 0)
  double wheel_speed_rear_raw = 0;
  std::uint16_t unknown_fields = 0;  // "label: value" pairs in status lines we do not know
  std::uint16_t lines = 0;           // status lines that made up this block
};

// A well-formed printable line that is none of the above (ENA:/ENB:/INA:/INB: debug prints,
// anything newer firmware adds). Counted as unknown; the text is kept for logs and fsae-decode.
struct UnknownLine {
  std::int64_t rx_time_ns = 0;
  std::uint16_t length = 0;
  std::array<char, kMaxLineBytes> text{};
};

// ParseError: a rejected line, offset at its first byte.
using drivers::ParseError;

static_assert(std::is_trivially_copyable_v<Ack>);
static_assert(std::is_trivially_copyable_v<ErrorReport>);
static_assert(std::is_trivially_copyable_v<Status>);
static_assert(std::is_trivially_copyable_v<UnknownLine>);

}  // namespace fsae::drivers::lowlevel
