#include "drivers/gpio/gpio_gpiod.hpp"

#include <gpiod.h>

#include <cerrno>
#include <cstring>
#include <gpiod.hpp>
#include <system_error>

namespace fsae::drivers::gpio {

struct GpiodChip::Impl {
  gpiod::chip chip;             // C++ bindings: lookup and validation
  ::gpiod_chip* raw = nullptr;  // C API handle for requests and value ioctls
  ~Impl() {
    if (raw != nullptr) ::gpiod_chip_close(raw);  // also releases its requested lines
  }
};

GpiodChip::GpiodChip(const std::string& chip_name)
    : name_(chip_name), impl_(std::make_unique<Impl>()) {
  const std::string where = "gpio chip '" + chip_name + "': ";
  try {
    impl_->chip.open(chip_name, gpiod::chip::OPEN_LOOKUP);
  } catch (const std::exception& e) {
    throw GpioError(where + "cannot open: " + e.what());
  }
  impl_->raw = ::gpiod_chip_open_lookup(chip_name.c_str());
  if (impl_->raw == nullptr) {
    throw GpioError(where + "cannot open: " + std::strerror(errno));
  }
  held_.reserve(64);
}

GpiodChip::~GpiodChip() = default;

LineHandle GpiodChip::request(const LineRequest& request) {
  const std::string where = "gpio chip '" + name_ + "': ";
  gpiod::line line;
  std::string what;
  try {
    if (!request.line_name.empty()) {
      what = "line '" + request.line_name + "'";
      line = impl_->chip.find_line(request.line_name);
    } else {
      what = "line offset " + std::to_string(request.offset);
      if (request.offset < 0) throw GpioError(where + "no " + what);
      line = impl_->chip.get_line(static_cast<unsigned>(request.offset));
    }
  } catch (const GpioError&) {
    throw;
  } catch (const std::exception& e) {
    throw GpioError(where + "no " + what + ": " + e.what());
  }
  if (!line) throw GpioError(where + "no " + what);
  if (line.is_used()) {
    throw GpioError(where + what + " already requested by '" + line.consumer() + "'");
  }
  ::gpiod_line* raw = ::gpiod_chip_get_line(impl_->raw, line.offset());
  if (raw == nullptr) throw GpioError(where + what + ": " + std::strerror(errno));
  const int flags = request.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  const int rc = request.direction == Direction::output
                     ? ::gpiod_line_request_output_flags(raw, request.consumer.c_str(), flags,
                                                         request.initial_active ? 1 : 0)
                     : ::gpiod_line_request_input_flags(raw, request.consumer.c_str(), flags);
  if (rc != 0) {
    throw GpioError(where + "cannot request " + what + " as " + to_string(request.direction) +
                    ": " + std::strerror(errno));
  }
  held_.push_back({raw, request.direction});
  return LineHandle{static_cast<std::uint32_t>(held_.size() - 1)};
}

bool GpiodChip::set(LineHandle line, bool active) noexcept {
  if (line.index >= held_.size()) return false;
  const Held& h = held_[line.index];
  if (h.direction != Direction::output) return false;
  return ::gpiod_line_set_value(h.line, active ? 1 : 0) == 0;
}

std::optional<bool> GpiodChip::get(LineHandle line) noexcept {
  if (line.index >= held_.size()) return std::nullopt;
  const int v = ::gpiod_line_get_value(held_[line.index].line);
  if (v < 0) return std::nullopt;
  return v != 0;
}

}  // namespace fsae::drivers::gpio
