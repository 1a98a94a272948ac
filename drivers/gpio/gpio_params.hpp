#pragma once
// The [drivers.gpio] parameters: which backend, which chip, and the named lines.
//
// Lines are one text value, a comma-separated list of
//     <name>=<in|out>:<offset or chip line name>[:active_low]
// e.g. "trip_relay=out:17,dash_estop=in:ESTOP_IN:active_low". A decimal number is an offset on
// the chip; anything else is the chip's own name for the line. parse_line_specs() validates it
// (names [a-z0-9_], unique names, offsets and chip line names) and says which entry is wrong.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "config/params.hpp"
#include "drivers/gpio/gpio.hpp"
#include "drivers/gpio/gpio_sim.hpp"

namespace fsae::drivers::gpio {

struct GpioParams {
  std::string backend;   // "sim" or "gpiod"
  std::string chip;      // gpiod: "gpiochip0", "/dev/gpiochip0", a label or a number
  std::string shm_name;  // sim: the shared-memory bank
  std::string consumer;  // label the kernel shows for our lines (gpioinfo)
  std::string lines;     // the line list above
};

const config::Section<GpioParams>& gpio_section();

struct LineSpec {
  std::string name;  // ours: "trip_relay"
  Direction direction = Direction::input;
  int offset = -1;  // on the chip, or -1 when chip_line_name is used
  std::string chip_line_name;
  bool active_low = false;
};

inline constexpr std::size_t kMaxLineSpecs = 64;

// Throws GpioError "drivers.gpio.lines entry 3 ('alarm=up:2'): direction must be 'in' or 'out'".
[[nodiscard]] std::vector<LineSpec> parse_line_specs(std::string_view text);

// The request for a spec (initial value inactive, the given consumer label).
[[nodiscard]] LineRequest to_request(const LineSpec& spec, const std::string& consumer);

// The bank a simulator creates for these specs: offset i is named after the spec at offset i
// (its chip line name, else its own name); specs given by chip line name take the free
// offsets in order; unused offsets below the highest are named "line<i>". Throws GpioError
// when an offset is beyond the simulated bank.
[[nodiscard]] std::vector<std::string> sim_line_names(const std::vector<LineSpec>& specs);

// The simulator's side: creates params.shm_name with sim_line_names(parse_line_specs(lines)).
// Start-up only (allocates, throws GpioError).
[[nodiscard]] SimHardware create_sim_hardware(const GpioParams& params);

// Start-up: opens the configured backend (may block; throws GpioError).
[[nodiscard]] std::unique_ptr<GpioChip> open_chip(const GpioParams& params);

}  // namespace fsae::drivers::gpio
