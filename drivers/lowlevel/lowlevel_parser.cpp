#include "drivers/lowlevel/lowlevel_parser.hpp"

#include <algorithm>

namespace fsae::drivers::lowlevel {
namespace {

// The firmware keeps at most 5 digits per command (ArrayLength = 5), so an echo has at most 5.
constexpr std::size_t kMaxAckDigits = 5;
// Status numbers: sensor counts and PWM fit 4 digits; 9 keeps int64 arithmetic exact.
constexpr std::size_t kMaxNumberDigits = 9;

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equals_ignore_case(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lower(x) == lower(y); });
}

// Labels the firmware prints (Low_Level_Code.ino's status report), and the wheel-speed labels
// we accept from later firmware (its exact text is not in the inventory; both spellings).
struct Label {
  std::string_view text;
  StatusField field;
};
constexpr Label kLabels[] = {
    {"Servo value", field_brake_servo},
    {"Accelerate value", field_throttle_pwm},
    {"Servo on", field_brake_servo_on},
    {"Steer target", field_steer_target},
    {"Steer value", field_steer_position},
    {"Steering PWM", field_steer_pwm},
    {"Emergency brake", field_emergency_brake},
    {"Front wheel speed", field_wheel_speed_front},
    {"Rear wheel speed", field_wheel_speed_rear},
    {"WSS1", field_wheel_speed_front},
    {"WSS2", field_wheel_speed_rear},
};

std::uint32_t field_of(std::string_view label) {
  for (const Label& l : kLabels) {
    if (equals_ignore_case(label, l.text)) return l.field;
  }
  return 0;
}

// "[-]digits[.digits]" at s[pos]; advances pos. Returns false if there is no number.
struct Number {
  std::int64_t whole = 0;
  std::int64_t fraction = 0;
  std::int64_t fraction_scale = 1;
  bool negative = false;
  bool has_fraction = false;
};
bool parse_number(std::string_view s, std::size_t& pos, Number& n) {
  if (pos < s.size() && s[pos] == '-') {
    n.negative = true;
    ++pos;
  }
  std::size_t digits = 0;
  while (pos < s.size() && is_digit(s[pos])) {
    if (++digits > kMaxNumberDigits) return false;
    n.whole = n.whole * 10 + (s[pos++] - '0');
  }
  if (digits == 0) return false;
  // A '.' followed by a digit is a decimal point; otherwise it ends the field.
  if (pos + 1 < s.size() && s[pos] == '.' && is_digit(s[pos + 1])) {
    ++pos;
    n.has_fraction = true;
    std::size_t fraction_digits = 0;
    while (pos < s.size() && is_digit(s[pos])) {
      if (++fraction_digits > kMaxNumberDigits) return false;
      n.fraction = n.fraction * 10 + (s[pos++] - '0');
      n.fraction_scale *= 10;
    }
  }
  return true;
}

enum class StatusParse { not_status, ok, malformed };

// Reads "label: value" fields separated by ".  " into `out`. Only a line whose first label is
// a known status label is a status line; anything else (e.g. "ENA:1") is not_status.
StatusParse parse_status_line(std::string_view s, Status& out) {
  std::size_t pos = 0;
  bool first = true;
  while (true) {
    while (pos < s.size() && s[pos] == ' ') ++pos;
    if (pos == s.size()) return first ? StatusParse::not_status : StatusParse::ok;
    const std::size_t colon = s.find(':', pos);
    if (colon == std::string_view::npos) {
      return first ? StatusParse::not_status : StatusParse::malformed;
    }
    std::string_view label = s.substr(pos, colon - pos);
    while (!label.empty() && label.back() == ' ') label.remove_suffix(1);
    const std::uint32_t field = field_of(label);
    if (first && field == 0) return StatusParse::not_status;
    first = false;
    pos = colon + 1;
    while (pos < s.size() && s[pos] == ' ') ++pos;
    Number n;
    if (!parse_number(s, pos, n)) return StatusParse::malformed;
    if (pos < s.size() && s[pos] == '.') ++pos;
    if (pos < s.size() && s[pos] != ' ') return StatusParse::malformed;
    if (field == 0) {
      ++out.unknown_fields;
      continue;
    }
    if ((out.present & field) != 0) return StatusParse::malformed;  // the same field twice
    out.present |= field;
    const double real = (n.negative ? -1.0 : 1.0) *
                        (static_cast<double>(n.whole) +
                         static_cast<double>(n.fraction) / static_cast<double>(n.fraction_scale));
    const bool is_flag = field == field_brake_servo_on || field == field_emergency_brake;
    const bool is_real = field == field_wheel_speed_front || field == field_wheel_speed_rear;
    if (!is_real && n.has_fraction) return StatusParse::malformed;
    if (is_flag && (n.negative || n.whole > 1)) return StatusParse::malformed;
    const auto integer = static_cast<std::int32_t>(n.negative ? -n.whole : n.whole);
    switch (field) {
      case field_brake_servo:
        out.brake_servo_us = integer;
        break;
      case field_throttle_pwm:
        out.throttle_pwm = integer;
        break;
      case field_brake_servo_on:
        out.brake_servo_on = integer != 0;
        break;
      case field_steer_target:
        out.steer_target_counts = integer;
        break;
      case field_steer_position:
        out.steer_position_counts = integer;
        break;
      case field_steer_pwm:
        out.steer_pwm = integer;
        break;
      case field_emergency_brake:
        out.emergency_brake = integer != 0;
        break;
      case field_wheel_speed_front:
        out.wheel_speed_front_raw = real;
        break;
      case field_wheel_speed_rear:
        out.wheel_speed_rear_raw = real;
        break;
      default:
        break;
    }
  }
}

bool parse_ack(std::string_view s, Ack& ack) {
  // s starts with "ACK".
  if (s.size() < 5) return false;
  const char letter = s[3];
  if (letter != 'S' && letter != 'B' && letter != 'A' && letter != 'R') return false;
  std::size_t pos = 4;
  const bool negative = s[pos] == '-';
  if (negative) ++pos;
  const std::size_t digits = s.size() - pos;
  if (digits == 0 || digits > kMaxAckDigits) return false;
  std::int32_t value = 0;
  for (; pos < s.size(); ++pos) {
    if (!is_digit(s[pos])) return false;
    value = value * 10 + (s[pos] - '0');
  }
  ack.command = static_cast<Command>(letter);
  ack.value = negative ? -value : value;
  return true;
}

bool printable(std::string_view s) {
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return (c >= 0x20 && c < 0x7f) || c == '\t'; });
}

// Fields copied from one status line into the block being assembled.
void merge(Status& into, const Status& line) {
  const std::uint32_t p = line.present;
  if (p & field_brake_servo) into.brake_servo_us = line.brake_servo_us;
  if (p & field_throttle_pwm) into.throttle_pwm = line.throttle_pwm;
  if (p & field_brake_servo_on) into.brake_servo_on = line.brake_servo_on;
  if (p & field_steer_target) into.steer_target_counts = line.steer_target_counts;
  if (p & field_steer_position) into.steer_position_counts = line.steer_position_counts;
  if (p & field_steer_pwm) into.steer_pwm = line.steer_pwm;
  if (p & field_emergency_brake) into.emergency_brake = line.emergency_brake;
  if (p & field_wheel_speed_front) into.wheel_speed_front_raw = line.wheel_speed_front_raw;
  if (p & field_wheel_speed_rear) into.wheel_speed_rear_raw = line.wheel_speed_rear_raw;
  into.present |= p;
  into.unknown_fields = static_cast<std::uint16_t>(into.unknown_fields + line.unknown_fields);
  ++into.lines;
}

}  // namespace

const char* meaning(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::command_too_long:
      return "command too long (more than 5 digits), ignored";
    case ErrorCode::emergency_brake_active:
      return "emergency brake active";
    case ErrorCode::watchdog:
      return "watchdog timeout, emergency brake engaged";
    case ErrorCode::brake_servo_timeout:
      return "brake servo on for more than 8 s, released";
    case ErrorCode::steering_driver_fault:
      return "steering motor driver fault, emergency brake engaged";
    case ErrorCode::command_timeout:
      return "no new command within the timeout";
    case ErrorCode::steering_sensor_range:
      return "steering sensor out of range, emergency brake engaged";
  }
  return "unknown error code";
}

void Parser::flush_pending(Outcome& out) {
  if (pending_.lines == 0) return;
  out.status_done = true;
  out.status = pending_;
  ++counters_.frames;
  pending_ = Status{};
}

void Parser::process_line(std::string_view line, std::uint64_t start, bool oversized,
                          Outcome& out) {
  out.status_done = false;
  out.kind = Outcome::Kind::none;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const auto reject = [&](const char* reason) {
    flush_pending(out);
    out.kind = Outcome::Kind::parse_error;
    out.parse_error = ParseError{reason, start};
  };
  if (oversized || line.size() > kMaxLineBytes) {
    ++counters_.oversized;
    ++counters_.resyncs;
    counters_.discarded_bytes += offset_ - start;
    reject("line too long");
    return;
  }
  if (line.empty()) {  // the blank line that ends a status block
    flush_pending(out);
    return;
  }
  const auto malformed = [&](const char* reason) {
    ++counters_.malformed;
    counters_.discarded_bytes += line.size();
    reject(reason);
  };
  if (!printable(line)) return malformed("control or non-ASCII bytes in line");

  if (line.starts_with("ACK")) {
    Ack ack;
    if (!parse_ack(line, ack)) return malformed("bad ACK line");
    flush_pending(out);
    ++counters_.frames;
    out.kind = Outcome::Kind::ack;
    out.ack = ack;
    return;
  }
  if (line.starts_with("ER")) {
    if (line.size() != 3 || line[2] < '0' || line[2] >= '0' + kErrorCodeCount) {
      return malformed("bad ER line (expected ER0..ER6)");
    }
    flush_pending(out);
    ++counters_.frames;
    out.kind = Outcome::Kind::error;
    out.error = ErrorReport{0, static_cast<ErrorCode>(line[2] - '0')};
    return;
  }
  if (line == "Finished booting") {
    flush_pending(out);
    ++counters_.frames;
    out.kind = Outcome::Kind::boot;
    return;
  }
  Status fields;
  switch (parse_status_line(line, fields)) {
    case StatusParse::ok:
      // A field already in the block means its blank line was lost: that block is done.
      if ((pending_.present & fields.present) != 0) flush_pending(out);
      merge(pending_, fields);
      return;
    case StatusParse::malformed:
      return malformed("bad status line");
    case StatusParse::not_status:
      break;
  }
  flush_pending(out);
  ++counters_.unknown;
  out.kind = Outcome::Kind::unknown;
  out.unknown.rx_time_ns = 0;
  out.unknown.length = static_cast<std::uint16_t>(line.size());
  std::copy(line.begin(), line.end(), out.unknown.text.begin());
}

}  // namespace fsae::drivers::lowlevel
