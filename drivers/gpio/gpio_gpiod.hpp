#pragma once
// libgpiod v1.6 backend (the character device /dev/gpiochipN).
//
// The C++ bindings (gpiod.hpp) open the chip and look lines up, which gives clear errors for a
// missing chip, name or offset and a line already in use. The request and the set/get path use
// libgpiod's C calls on the same lines, because in v1.6 the C++ line::set_value() and
// get_value() build a temporary line_bulk (operator new per call, seen in libgpiodcxx.a),
// while gpiod_line_set_value()/get_value() are one ioctl with no allocation.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "drivers/gpio/gpio.hpp"

struct gpiod_line;

namespace fsae::drivers::gpio {

class GpiodChip final : public GpioChip {
 public:
  // Start-up: opens the chip by name, path, label or number (gpiod's OPEN_LOOKUP). Throws
  // GpioError "gpio chip '<name>': cannot open: <reason>" when there is no such chip.
  explicit GpiodChip(const std::string& chip_name);
  ~GpiodChip() override;

  [[nodiscard]] LineHandle request(const LineRequest& request) override;
  [[nodiscard]] bool set(LineHandle line, bool active) noexcept override;
  [[nodiscard]] std::optional<bool> get(LineHandle line) noexcept override;
  [[nodiscard]] const std::string& name() const noexcept override { return name_; }

 private:
  struct Impl;
  struct Held {
    ::gpiod_line* line;
    Direction direction;
  };
  std::string name_;
  std::unique_ptr<Impl> impl_;
  std::vector<Held> held_;
};

}  // namespace fsae::drivers::gpio
