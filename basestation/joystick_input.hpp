#pragma once
// The joystick's pure half (issue 14, Drive): evdev records (linux/input.h `struct
// input_event`) cut from a byte stream, applied to a state, and the raw axes normalised with
// deadband, inversion and clamping. No file descriptor here (style.md §9): the same code runs
// on /dev/input/event*, a FIFO in the tests and a capture.

#include <cstddef>
#include <cstdint>
#include <span>

namespace fsae::basestation {

struct AxisConfig {
  int code = 0;     // ABS_* axis code (linux/input-event-codes.h)
  int min_raw = 0;  // its range, from EVIOCGABS or the configuration
  int max_raw = 0;
  bool invert = false;  // e.g. a pedal that rests at max_raw
  double deadband = 0;  // fraction of the output range read as 0 (steering: around centre)
};

struct JoystickConfig {
  AxisConfig steering;     // centred: -1 .. 1
  AxisConfig throttle;     // 0 .. 1
  AxisConfig brake;        // 0 .. 1
  int deadman_button = 0;  // EV_KEY code that must be held; 0 = none (always held)
};

// A centred axis (steering) to -1..1, or a one-sided one (pedals) to 0..1. Raw values outside
// the range clamp to its ends; a degenerate range (min >= max) reads 0.
[[nodiscard]] double normalise_centred(int raw, const AxisConfig& a) noexcept;
[[nodiscard]] double normalise_pedal(int raw, const AxisConfig& a) noexcept;

struct InputEvent {
  std::uint16_t type = 0;
  std::uint16_t code = 0;
  std::int32_t value = 0;
};

struct JoystickState {
  int steering_raw = 0, throttle_raw = 0, brake_raw = 0;
  bool deadman_down = false;
  std::uint64_t events = 0;       // records applied
  std::uint64_t syn_dropped = 0;  // SYN_DROPPED: the kernel's buffer overflowed
};

// A state whose axes rest: steering centred, pedals at their released end. Used on (re)open,
// so a joystick that comes back never drives with the values it had when it went.
[[nodiscard]] JoystickState resting_state(const JoystickConfig& c) noexcept;

// Applies one record; true when it changed an input.
bool apply(JoystickState& s, const InputEvent& e, const JoystickConfig& c) noexcept;

struct StickOutput {
  double steering = 0, throttle = 0, brake = 1;
  bool deadman_held = false;
};
[[nodiscard]] StickOutput output(const JoystickState& s, const JoystickConfig& c) noexcept;

// Cuts a byte stream into input_event records (a read(2) of a FIFO may end mid-record).
class EventParser {
 public:
  static constexpr std::size_t kRecordBytes = 24;  // sizeof(input_event) on 64-bit Linux
  // Calls on_event for each complete record; keeps the rest for the next call.
  template <class OnEvent>
  void feed(std::span<const std::uint8_t> bytes, OnEvent&& on_event) {
    for (const std::uint8_t b : bytes) {
      buf_[have_++] = b;
      if (have_ == kRecordBytes) {
        on_event(parse(buf_));
        have_ = 0;
      }
    }
  }
  void reset() noexcept { have_ = 0; }

 private:
  [[nodiscard]] static InputEvent parse(const std::uint8_t* record) noexcept;
  std::uint8_t buf_[kRecordBytes]{};
  std::size_t have_ = 0;
};

}  // namespace fsae::basestation
