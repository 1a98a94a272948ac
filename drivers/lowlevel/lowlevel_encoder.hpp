#pragma once
// Host -> Arduino command lines (research/original-system.md §2.4), without the original host's
// bugs: every line ends in '\n' (the original's bare "R" and "E" had none, so "R" swallowed the
// next steering line), and an out-of-range value is rejected, never sent.
//
// Real-time safe: no allocation, no exceptions, no system calls; the caller owns the buffer.

#include <cstddef>
#include <cstdint>
#include <span>

namespace fsae::drivers::lowlevel {

// Ranges the firmware maps (Low_Level_Code.ino: constrain(S, -128, 127), constrain(B|A, 0, 255)).
inline constexpr int kSteerMin = -128;  // full left
inline constexpr int kSteerMax = 127;   // full right
inline constexpr int kPedalMax = 255;   // brake level and throttle level, 0 = off

// Longest encodings: "S-128\n" is 6 bytes; "B255\nA0\n" 8; a whole frame 14.
inline constexpr std::size_t kMaxSteerLineBytes = 6;
inline constexpr std::size_t kMaxDriveBytes = 8;
inline constexpr std::size_t kMaxFrameBytes = 16;

enum class EncodeError : std::uint8_t {
  none = 0,
  steer_out_of_range,     // steer_cmd outside [-128, 127]
  throttle_out_of_range,  // throttle_cmd outside [0, 255]
  brake_out_of_range,     // brake_cmd outside [0, 255]
  throttle_and_brake,     // both non-zero: the link carries one or the other
  buffer_too_small,       // the caller's buffer cannot hold the line(s)
};

// "steer_cmd out of range [-128, 127]" etc.; a static string.
[[nodiscard]] const char* to_string(EncodeError error) noexcept;

struct EncodeResult {
  std::size_t size = 0;  // bytes written; 0 on error, and then the buffer is untouched
  EncodeError error = EncodeError::none;
  [[nodiscard]] bool ok() const noexcept { return error == EncodeError::none; }
};

// What one writer cycle sends: steering, and throttle or brake (never both).
struct ActuatorCommand {
  int steer_cmd = 0;     // -128..127, negative = left (raw firmware units)
  int throttle_cmd = 0;  // 0..255
  int brake_cmd = 0;     // 0..255
};

// "S<steer>\n".
[[nodiscard]] EncodeResult encode_steer(int steer_cmd, std::span<char> out) noexcept;

// "B<brake>\nA0\n" when braking, else "B0\nA<throttle>\n" (the original's order: the brake
// line first, so a throttle never rises before the brake is released).
[[nodiscard]] EncodeResult encode_drive(int throttle_cmd, int brake_cmd,
                                        std::span<char> out) noexcept;

// "R0\n": clears the firmware's latched emergency brake where the reset handler is compiled
// in. A full line, so the next command is parsed on its own.
[[nodiscard]] EncodeResult encode_reset(std::span<char> out) noexcept;

// Steering line then drive lines; all-or-nothing: any invalid field writes nothing.
[[nodiscard]] EncodeResult encode_frame(const ActuatorCommand& command,
                                        std::span<char> out) noexcept;

}  // namespace fsae::drivers::lowlevel
