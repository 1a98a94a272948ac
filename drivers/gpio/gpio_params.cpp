#include "drivers/gpio/gpio_params.hpp"

#include <algorithm>
#include <charconv>

#include "drivers/gpio/gpio_gpiod.hpp"

namespace fsae::drivers::gpio {
namespace {

// The safety hardware of the original car (research/original-system.md §2.5, the PIC's pins)
// plus the watchdog's "alive" toggle (design.md §5). Offsets are the simulated bank's; a real
// chip needs its own list. The brake is fail-safe (issue 13 item 5): brake_release is active
// high, so only a live supervisor driving it high releases the brake, and a dead process, a
// low line or a cut wire apply it (the PIC's interlock was active when RA1 was low, which a
// dead output also gave, but nothing held the brake once the process died). The dash e-stop,
// arm button and throttle-pedal switch read low when pressed, as on the PIC. The
// heartbeat-bypass button's polarity is not in the inventory: active-high here. The two sense
// inputs are the read-back the PIC lacked (issue 13 item 5): drive power after the relay and
// the brake applied, both active high, so a cut wire reads "no power, brake released" and
// disagrees with the command in some state (at the latest when arming closes the relay).
constexpr const char* kDefaultLines =
    "trip_relay=out:0,brake_release=out:1,alarm=out:2,estop_led=out:3,"
    "hb_led=out:4,throttle_led=out:5,brakeil_led=out:6,alive=out:7,"
    "dash_estop=in:8:active_low,arm_button=in:9:active_low,throttle_switch=in:10:active_low,"
    "hb_bypass=in:11,drive_power_sense=in:12,brake_sense=in:13";

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = s.find(sep, start);
    out.push_back(s.substr(start, end == std::string_view::npos ? s.npos : end - start));
    if (end == std::string_view::npos) return out;
    start = end + 1;
  }
}

bool valid_name(std::string_view s) {
  return !s.empty() && s.size() < kSimNameBytes && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

bool valid_chip_line_name(std::string_view s) {
  return !s.empty() && s.size() < kSimNameBytes && std::all_of(s.begin(), s.end(), [](char c) {
    return c > ' ' && c < 0x7f && c != ',' && c != ':' && c != '=';
  });
}

}  // namespace

const char* to_string(Direction direction) noexcept {
  return direction == Direction::output ? "output" : "input";
}

const config::Section<GpioParams>& gpio_section() {
  using P = GpioParams;
  static const config::Section<P> section{
      "drivers.gpio",
      {
          config::text("backend", &P::backend, "sim", {"sim", "gpiod"},
                       "GPIO backend: shared-memory simulation or libgpiod on a real chip"),
          config::text("chip", &P::chip, "gpiochip0", {},
                       "gpiod chip: name, /dev path, label or number"),
          config::text("shm_name", &P::shm_name, "/fsae_gpio_sim", {},
                       "Shared-memory name of the simulated GPIO bank"),
          config::text("consumer", &P::consumer, "fsae", {},
                       "Consumer label the kernel shows for our lines"),
          config::text("lines", &P::lines, kDefaultLines, {},
                       "Named lines: name=in|out:offset-or-chip-line-name[:active_low],..."),
      }};
  return section;
}

std::vector<LineSpec> parse_line_specs(std::string_view text) {
  std::vector<LineSpec> specs;
  if (text.empty()) return specs;
  const auto entries = split(text, ',');
  if (entries.size() > kMaxLineSpecs) {
    throw GpioError("drivers.gpio.lines: " + std::to_string(entries.size()) + " entries, at most " +
                    std::to_string(kMaxLineSpecs));
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string_view entry = entries[i];
    const auto fail = [&](const std::string& why) {
      throw GpioError("drivers.gpio.lines entry " + std::to_string(i + 1) + " ('" +
                      std::string(entry) + "'): " + why);
    };
    const std::size_t eq = entry.find('=');
    if (eq == std::string_view::npos) fail("expected name=in|out:where[:active_low]");
    LineSpec spec;
    spec.name = std::string(entry.substr(0, eq));
    if (!valid_name(spec.name)) fail("name must be 1 to 31 characters of [a-z0-9_]");
    const auto parts = split(entry.substr(eq + 1), ':');
    if (parts.size() < 2 || parts.size() > 3) fail("expected name=in|out:where[:active_low]");
    if (parts[0] == "in") {
      spec.direction = Direction::input;
    } else if (parts[0] == "out") {
      spec.direction = Direction::output;
    } else {
      fail("direction must be 'in' or 'out'");
    }
    const std::string_view where = parts[1];
    int offset = 0;
    const auto [end, ec] = std::from_chars(where.data(), where.data() + where.size(), offset);
    if (ec == std::errc{} && end == where.data() + where.size()) {
      if (offset < 0 || offset > 65535) fail("offset must be 0 to 65535");
      spec.offset = offset;
    } else if (!where.empty() && (where[0] == '-' || (where[0] >= '0' && where[0] <= '9'))) {
      fail("offset must be a decimal number 0 to 65535");
    } else if (valid_chip_line_name(where)) {
      spec.chip_line_name = std::string(where);
    } else {
      fail("expected a line offset or a chip line name of 1 to 31 printable characters");
    }
    if (parts.size() == 3) {
      if (parts[2] != "active_low") fail("the only flag is 'active_low'");
      spec.active_low = true;
    }
    for (const LineSpec& other : specs) {
      if (other.name == spec.name) fail("line name '" + spec.name + "' given twice");
      if (spec.offset >= 0 && other.offset == spec.offset) {
        fail("offset " + std::to_string(spec.offset) + " already used by '" + other.name + "'");
      }
      if (!spec.chip_line_name.empty() && other.chip_line_name == spec.chip_line_name) {
        fail("chip line '" + spec.chip_line_name + "' already used by '" + other.name + "'");
      }
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

LineRequest to_request(const LineSpec& spec, const std::string& consumer) {
  LineRequest r;
  r.line_name = spec.chip_line_name;
  r.offset = spec.offset;
  r.direction = spec.direction;
  r.active_low = spec.active_low;
  r.initial_active = false;
  r.consumer = consumer;
  return r;
}

std::vector<std::string> sim_line_names(const std::vector<LineSpec>& specs) {
  std::vector<std::string> names;
  std::vector<bool> taken;
  const auto grow = [&](std::size_t n) {
    if (n > kSimMaxLines) {
      throw GpioError("sim gpio: " + std::to_string(n) + " lines needed, the bank has " +
                      std::to_string(kSimMaxLines));
    }
    while (names.size() < n) {
      names.push_back("line" + std::to_string(names.size()));
      taken.push_back(false);
    }
  };
  for (const LineSpec& s : specs) {
    if (s.offset < 0) continue;
    const auto at = static_cast<std::size_t>(s.offset);
    grow(at + 1);
    names[at] = s.chip_line_name.empty() ? s.name : s.chip_line_name;
    taken[at] = true;
  }
  for (const LineSpec& s : specs) {
    if (s.offset >= 0) continue;
    std::size_t at = 0;
    while (at < taken.size() && taken[at]) ++at;
    grow(at + 1);
    names[at] = s.chip_line_name;
    taken[at] = true;
  }
  return names;
}

SimHardware create_sim_hardware(const GpioParams& params) {
  const auto names = sim_line_names(parse_line_specs(params.lines));
  return SimHardware::create(params.shm_name, names);
}

std::unique_ptr<GpioChip> open_chip(const GpioParams& params) {
  if (params.backend == "gpiod") return std::make_unique<GpiodChip>(params.chip);
  if (params.backend == "sim") return std::make_unique<SimChip>(params.shm_name);
  throw GpioError("drivers.gpio.backend: unknown backend '" + params.backend + "'");
}

}  // namespace fsae::drivers::gpio
