#include "drivers/lowlevel/lowlevel_encoder.hpp"

namespace fsae::drivers::lowlevel {
namespace {

// Lines are rendered into a local buffer first and copied only when they all fit, so an error
// never leaves a partial line in the caller's buffer.
struct Scratch {
  char bytes[kMaxFrameBytes];
  std::size_t size = 0;
  // "<letter><value>\n". The caller has checked the range (|value| <= 255, at most 3 digits),
  // so a frame of three lines always fits; the bounds check only keeps the compiler's
  // overflow analysis (and a future caller's mistake) honest.
  void line(char letter, int value) noexcept {
    char digits[4];
    int n = 0;
    unsigned magnitude = value < 0 ? static_cast<unsigned>(-value) : static_cast<unsigned>(value);
    do {
      digits[n++] = static_cast<char>('0' + magnitude % 10U);
      magnitude /= 10U;
    } while (magnitude != 0 && n < 4);
    put(letter);
    if (value < 0) put('-');
    while (n > 0) put(digits[--n]);
    put('\n');
  }
  void put(char c) noexcept {
    if (size < sizeof bytes) bytes[size++] = c;
  }
  EncodeResult copy_to(std::span<char> out) const noexcept {
    if (size > out.size()) return {0, EncodeError::buffer_too_small};
    for (std::size_t i = 0; i < size; ++i) out[i] = bytes[i];
    return {size, EncodeError::none};
  }
  void drive(int throttle_cmd, int brake_cmd) noexcept {
    line('B', brake_cmd);
    line('A', throttle_cmd);
  }
};

EncodeError check_drive(int throttle_cmd, int brake_cmd) noexcept {
  if (throttle_cmd < 0 || throttle_cmd > kPedalMax) return EncodeError::throttle_out_of_range;
  if (brake_cmd < 0 || brake_cmd > kPedalMax) return EncodeError::brake_out_of_range;
  if (throttle_cmd != 0 && brake_cmd != 0) return EncodeError::throttle_and_brake;
  return EncodeError::none;
}

}  // namespace

const char* to_string(EncodeError error) noexcept {
  switch (error) {
    case EncodeError::none:
      return "ok";
    case EncodeError::steer_out_of_range:
      return "steer_cmd out of range [-128, 127]";
    case EncodeError::throttle_out_of_range:
      return "throttle_cmd out of range [0, 255]";
    case EncodeError::brake_out_of_range:
      return "brake_cmd out of range [0, 255]";
    case EncodeError::throttle_and_brake:
      return "throttle_cmd and brake_cmd both non-zero";
    case EncodeError::buffer_too_small:
      return "output buffer too small";
  }
  return "unknown encode error";
}

EncodeResult encode_steer(int steer_cmd, std::span<char> out) noexcept {
  if (steer_cmd < kSteerMin || steer_cmd > kSteerMax) return {0, EncodeError::steer_out_of_range};
  Scratch scratch;
  scratch.line('S', steer_cmd);
  return scratch.copy_to(out);
}

EncodeResult encode_drive(int throttle_cmd, int brake_cmd, std::span<char> out) noexcept {
  if (const EncodeError e = check_drive(throttle_cmd, brake_cmd); e != EncodeError::none) {
    return {0, e};
  }
  Scratch scratch;
  scratch.drive(throttle_cmd, brake_cmd);
  return scratch.copy_to(out);
}

EncodeResult encode_reset(std::span<char> out) noexcept {
  Scratch scratch;
  scratch.line('R', 0);
  return scratch.copy_to(out);
}

EncodeResult encode_frame(const ActuatorCommand& command, std::span<char> out) noexcept {
  if (command.steer_cmd < kSteerMin || command.steer_cmd > kSteerMax) {
    return {0, EncodeError::steer_out_of_range};
  }
  if (const EncodeError e = check_drive(command.throttle_cmd, command.brake_cmd);
      e != EncodeError::none) {
    return {0, e};
  }
  Scratch scratch;
  scratch.line('S', command.steer_cmd);
  scratch.drive(command.throttle_cmd, command.brake_cmd);
  return scratch.copy_to(out);
}

}  // namespace fsae::drivers::lowlevel
