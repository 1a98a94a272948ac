#include "car/app/ctl_words.hpp"

#include <charconv>
#include <cmath>
#include <optional>

namespace fsae::car {
namespace {

CtlParse fail(std::string error) {
  CtlParse p;
  p.error = std::move(error);
  return p;
}

// The whole word as a finite number, or nothing ("0.5x", "", "nan" are not numbers).
std::optional<double> number(const std::string& word) {
  double v = 0;
  const char* end = word.data() + word.size();
  const auto r = std::from_chars(word.data(), end, v);
  if (r.ec != std::errc{} || r.ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<msg::CarMode> mode_named(const std::string& word) {
  for (std::uint8_t m = 0; m < msg::kCarModeCount; ++m) {
    const auto mode = static_cast<msg::CarMode>(m);
    if (word == msg::to_string(mode)) return mode;
  }
  return std::nullopt;
}

msg::OperatorCommand base(msg::OperatorCommandKind kind) {
  msg::OperatorCommand c{};
  c.version = msg::OperatorCommand::kVersion;
  c.kind = static_cast<std::uint8_t>(kind);
  return c;
}

CtlParse ok(CtlAction action, const msg::OperatorCommand& c, std::string map_file = {}) {
  CtlParse p;
  p.ok = true;
  p.request.action = action;
  p.request.command = c;
  p.request.map_file = std::move(map_file);
  return p;
}

CtlParse parse_mode(std::span<const std::string> w) {
  if (w.size() < 2) return fail("mode: which mode? (idle|record|autonomous|manual|stopped)");
  const auto mode = mode_named(w[1]);
  if (!mode) {
    return fail("mode: expected idle|record|autonomous|manual|stopped, got '" + w[1] + "'");
  }
  msg::OperatorCommand c = base(msg::OperatorCommandKind::set_mode);
  c.mode = static_cast<std::uint8_t>(*mode);
  if (*mode == msg::CarMode::autonomous && w.size() == 4 && w[2] == "--laps") {
    const auto laps = number(w[3]);
    if (!laps || *laps < 1 || *laps > 65535 || *laps != std::floor(*laps)) {
      return fail("mode autonomous: --laps must be a whole number in [1, 65535], got '" + w[3] +
                  "'");
    }
    c.laps = static_cast<std::uint16_t>(*laps);
  } else if (w.size() != 2) {
    return fail(*mode == msg::CarMode::autonomous
                    ? "mode autonomous: expected nothing or --laps N after it"
                    : "mode " + w[1] + ": takes no argument");
  }
  return ok(CtlAction::command, c);
}

CtlParse parse_drive(std::span<const std::string> w) {
  if (w.size() != 4) return fail("drive: expected STEER THROTTLE BRAKE");
  struct Axis {
    const char* name;
    double min, max;
  };
  const Axis axes[3] = {{"STEER", -1, 1}, {"THROTTLE", 0, 1}, {"BRAKE", 0, 1}};
  float values[3] = {};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto v = number(w[i + 1]);
    if (!v || *v < axes[i].min || *v > axes[i].max) {
      char range[32];
      std::snprintf(range, sizeof range, "[%g, %g]", axes[i].min, axes[i].max);
      return fail("drive: " + std::string(axes[i].name) + " must be a number in " + range +
                  ", got '" + w[i + 1] + "'");
    }
    values[i] = static_cast<float>(*v);
  }
  if (values[1] > 0 && values[2] > 0) return fail("drive: THROTTLE and BRAKE cannot both be > 0");
  msg::OperatorCommand c = base(msg::OperatorCommandKind::manual_drive);
  c.steering = values[0];
  c.throttle = values[1];
  c.brake = values[2];
  return ok(CtlAction::command, c);
}

}  // namespace

CtlParse parse_ctl_words(std::span<const std::string> w) {
  if (w.empty()) return fail(std::string("no command; ") + kCtlUsage);
  const std::string& verb = w[0];
  if (verb == "mode") return parse_mode(w);
  if (verb == "drive") return parse_drive(w);
  if (verb == "load-map") {
    if (w.size() != 2 || w[1].empty()) return fail("load-map: expected one FILE");
    return ok(CtlAction::load_map, base(msg::OperatorCommandKind::load_map), w[1]);
  }
  if (verb == "save-recording" || verb == "status") {
    if (w.size() != 1) return fail(verb + ": takes no argument");
    if (verb == "status") return ok(CtlAction::status, base(msg::OperatorCommandKind::none));
    return ok(CtlAction::command, base(msg::OperatorCommandKind::save_recording));
  }
  return fail("unknown word '" + verb + "'; " + kCtlUsage);
}

}  // namespace fsae::car
