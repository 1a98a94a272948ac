// fsae-decode's view of the low-level link: one JSON object per Arduino line (or status
// block). Not real-time: builds JSON objects.

#include <memory>
#include <string>

#include "drivers/lowlevel/lowlevel_parser.hpp"
#include "drivers/stream_decoder.hpp"

namespace fsae::drivers {
namespace {

using nlohmann::ordered_json;

ordered_json to_json(const lowlevel::Status& s) {
  using namespace lowlevel;
  ordered_json j{{"type", "status"}};
  if (s.present & field_brake_servo) j["brake_servo_us"] = s.brake_servo_us;
  if (s.present & field_throttle_pwm) j["throttle_pwm_raw"] = s.throttle_pwm;
  if (s.present & field_brake_servo_on) j["brake_servo_on"] = s.brake_servo_on;
  if (s.present & field_steer_target) j["steer_target_counts"] = s.steer_target_counts;
  if (s.present & field_steer_position) j["steer_position_counts"] = s.steer_position_counts;
  if (s.present & field_steer_pwm) j["steer_pwm_raw"] = s.steer_pwm;
  if (s.present & field_emergency_brake) j["emergency_brake"] = s.emergency_brake;
  if (s.present & field_wheel_speed_front) j["wheel_speed_front_raw"] = s.wheel_speed_front_raw;
  if (s.present & field_wheel_speed_rear) j["wheel_speed_rear_raw"] = s.wheel_speed_rear_raw;
  if (s.unknown_fields != 0) j["unknown_fields"] = s.unknown_fields;
  j["lines"] = s.lines;
  return j;
}

class LowLevelDecoder final : public StreamDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, const JsonSink& emit) override {
    parser_.feed(bytes, Visitor{emit});
  }
  [[nodiscard]] ParserCounters counters() const override { return parser_.counters(); }

 private:
  struct Visitor {
    const JsonSink& emit;
    void operator()(const lowlevel::Ack& a) const {
      emit(ordered_json{{"type", "ACK"},
                        {"command", std::string(1, static_cast<char>(a.command))},
                        {"value", a.value}});
    }
    void operator()(const lowlevel::ErrorReport& e) const {
      emit(ordered_json{{"type", "ER"},
                        {"code", static_cast<int>(e.code)},
                        {"meaning", lowlevel::meaning(e.code)}});
    }
    void operator()(const lowlevel::Booted&) const { emit(ordered_json{{"type", "boot"}}); }
    void operator()(const lowlevel::Status& s) const { emit(to_json(s)); }
    void operator()(const lowlevel::UnknownLine& u) const {
      emit(ordered_json{{"type", "unknown"}, {"text", std::string(u.text.data(), u.length)}});
    }
    void operator()(const lowlevel::ParseError& e) const {
      emit(ordered_json{{"type", "error"}, {"reason", e.reason}, {"offset", e.offset}});
    }
  };

  lowlevel::Parser parser_;
};

}  // namespace

std::unique_ptr<StreamDecoder> make_lowlevel_decoder() {
  return std::make_unique<LowLevelDecoder>();
}

}  // namespace fsae::drivers
