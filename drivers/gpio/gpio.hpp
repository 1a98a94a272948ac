#pragma once
// One interface for GPIO output and input lines (design.md §2: the watchdog drives the safety
// lines; §5: the "alive" toggle), with two backends: libgpiod v1.6 on a real chip
// (gpio_gpiod.hpp) and a POSIX shared-memory simulation (gpio_sim.hpp) that fsae-sim and the
// tests drive from another process.
//
// Values are logical: set(h, true) means "active"; a line requested active_low is then driven
// low. Blocking and allocation, per call:
//   request()        start-up only: may block (opens files, ioctls, shm), allocates, throws.
//   set(), get()     never allocate, never throw. Sim: one atomic store/load. gpiod: one
//                    GPIOHANDLE ioctl, which does not sleep for SoC GPIO but may for a GPIO
//                    expander on I2C/SPI (the kernel's can_sleep lines): keep those off the loop.
//   destructor       releases every line it requested (may block).

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace fsae::drivers::gpio {

enum class Direction : std::uint8_t { input = 0, output = 1 };

[[nodiscard]] const char* to_string(Direction direction) noexcept;

struct LineRequest {
  std::string line_name;  // find the line by its name on the chip when non-empty...
  int offset = -1;        // ...else by its offset on the chip
  Direction direction = Direction::input;
  bool active_low = false;
  bool initial_active = false;  // outputs: the logical value at the moment of the request
  std::string consumer = "fsae";
};

// Every failure names the chip and the line, e.g.
// "gpio chip 'gpiochip7': cannot open: No such file or directory".
class GpioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An index into the chip object's table of requested lines; cheap to copy.
struct LineHandle {
  static constexpr std::uint32_t kInvalid = 0xffffffffU;
  std::uint32_t index = kInvalid;
  [[nodiscard]] bool valid() const noexcept { return index != kInvalid; }
};

class GpioChip {
 public:
  virtual ~GpioChip() = default;
  GpioChip() = default;
  GpioChip(const GpioChip&) = delete;
  GpioChip& operator=(const GpioChip&) = delete;

  // Start-up only (may block, allocates). Throws GpioError: no such line name or offset, the
  // line is already requested (by anyone), or the chip refuses.
  [[nodiscard]] virtual LineHandle request(const LineRequest& request) = 0;

  // Drives an output to its logical value. False for an invalid handle, an input, or a
  // failing ioctl. Allocation-free; see the header comment for blocking.
  [[nodiscard]] virtual bool set(LineHandle line, bool active) noexcept = 0;

  // Logical value of an input or output; nullopt for an invalid handle or a failing ioctl.
  [[nodiscard]] virtual std::optional<bool> get(LineHandle line) noexcept = 0;

  // "gpiochip0" or "sim:/fsae_gpio": for messages.
  [[nodiscard]] virtual const std::string& name() const noexcept = 0;
};

}  // namespace fsae::drivers::gpio
