// fsae-decode's view of the IBEO Lux stream: one JSON object per message. Not real-time.
// A scan's points go in one array of rows whose column names are listed once in "point_fields",
// so a 2000-point scan is one line of about 50 kB rather than 2000 objects with repeated keys.

#include <cmath>
#include <memory>

#include "drivers/ibeo/ibeo_parser.hpp"
#include "drivers/stream_decoder.hpp"

namespace fsae::drivers {
namespace {

using nlohmann::ordered_json;
namespace ib = ibeo;

// Shortest decimal that keeps the resolution the wire had: cm for lengths, 1e-5 rad for angles
// (a Lux tick is 5.5e-4 rad). Dividing by a power of ten gives the double nearest the decimal,
// which prints shortest.
double round_to(double value, double per_unit) {
  return std::round(value * per_unit) / per_unit;
}
double m(float v) {
  return round_to(v, 100.0);
}
double rad(float v) {
  return round_to(v, 1e5);
}

void put_header(ordered_json& j, const ib::IbeoHeader& h) {
  j["offset"] = h.stream_offset;
  j["device_id"] = h.device_id;
  j["sent_time_unix_ns"] = h.sent_time_unix_ns;
}

ordered_json to_json(const ib::IbeoScan& s) {
  ordered_json j;
  j["type"] = "scan";
  put_header(j, s.header);
  j["scan_number"] = s.scan_number;
  j["scanner_status"] = s.scanner_status;
  j["scan_flags"] = s.scan_flags;
  j["start_time_unix_ns"] = s.start_time_unix_ns;
  j["end_time_unix_ns"] = s.end_time_unix_ns;
  j["ticks_per_rotation"] = s.ticks_per_rotation;
  j["start_angle_rad"] = rad(s.start_angle_rad);
  j["end_angle_rad"] = rad(s.end_angle_rad);
  j["mount"] = {{"x_m", m(s.mount_x_m)},
                {"y_m", m(s.mount_y_m)},
                {"z_m", m(s.mount_z_m)},
                {"yaw_rad", rad(s.mount_yaw_rad)},
                {"pitch_rad", rad(s.mount_pitch_rad)},
                {"roll_rad", rad(s.mount_roll_rad)}};
  j["point_count"] = s.point_count;
  j["points_dropped"] = s.points_dropped;
  j["point_fields"] = {"layer", "echo", "flags", "angle_rad", "range_m", "echo_pulse_width_m"};
  ordered_json points = ordered_json::array();
  for (std::uint32_t i = 0; i < s.point_count; ++i) {
    const ib::IbeoScanPoint& p = s.points[i];
    points.push_back(
        {p.layer, p.echo, p.flags, rad(p.angle_rad), m(p.range_m), m(p.echo_pulse_width_m)});
  }
  j["points"] = std::move(points);
  return j;
}

ordered_json to_json(const ib::IbeoObjectList& l) {
  ordered_json j;
  j["type"] = "objects";
  put_header(j, l.header);
  j["scan_start_time_unix_ns"] = l.scan_start_time_unix_ns;
  j["object_count"] = l.object_count;
  j["objects_dropped"] = l.objects_dropped;
  ordered_json objects = ordered_json::array();
  for (std::uint32_t i = 0; i < l.object_count; ++i) {
    const ib::IbeoObject& o = l.objects[i];
    ordered_json contour = ordered_json::array();
    for (std::uint16_t c = 0; c < o.contour_count; ++c) {
      contour.push_back({m(o.contour[c].x_m), m(o.contour[c].y_m)});
    }
    objects.push_back({{"id", o.id},
                       {"age_scans", o.age_scans},
                       {"classification", o.classification},
                       {"classification_certainty_pct", o.classification_certainty_pct},
                       {"reference_x_m", m(o.reference_x_m)},
                       {"reference_y_m", m(o.reference_y_m)},
                       {"closest_x_m", m(o.closest_x_m)},
                       {"closest_y_m", m(o.closest_y_m)},
                       {"box_center_x_m", m(o.box_center_x_m)},
                       {"box_center_y_m", m(o.box_center_y_m)},
                       {"box_length_m", m(o.box_length_m)},
                       {"box_width_m", m(o.box_width_m)},
                       {"box_orientation_rad", rad(o.box_orientation_rad)},
                       {"absolute_velocity_invalid", o.absolute_velocity_invalid},
                       {"absolute_velocity_x_mps", m(o.absolute_velocity_x_mps)},
                       {"absolute_velocity_y_mps", m(o.absolute_velocity_y_mps)},
                       {"relative_velocity_x_mps", m(o.relative_velocity_x_mps)},
                       {"relative_velocity_y_mps", m(o.relative_velocity_y_mps)},
                       {"contour_xy_m", std::move(contour)}});
  }
  j["objects"] = std::move(objects);
  return j;
}

ordered_json to_json(const ib::IbeoErrorWarning& e) {
  ordered_json j;
  j["type"] = "error_warning";
  put_header(j, e.header);
  j["error_register_1"] = e.error_register_1;
  j["error_register_2"] = e.error_register_2;
  j["warning_register_1"] = e.warning_register_1;
  j["warning_register_2"] = e.warning_register_2;
  // Only the raised flags: a healthy sensor's line stays short.
  ordered_json raised = ordered_json::array();
  const std::pair<const char*, bool> flags[] = {
      {"scan_buffer_incomplete", e.scan_buffer_incomplete},
      {"scan_buffer_overflow", e.scan_buffer_overflow},
      {"apd_under_temperature", e.apd_under_temperature},
      {"apd_over_temperature", e.apd_over_temperature},
      {"sensor_defect", e.sensor_defect},
      {"motor_fault", e.motor_fault},
      {"no_scan_data", e.no_scan_data},
      {"config_data_bad", e.config_data_bad},
      {"parameters_bad", e.parameters_bad},
      {"processing_timeout", e.processing_timeout},
      {"flexres_parameter_error", e.flexres_parameter_error},
      {"internal_comms_warning", e.internal_comms_warning},
      {"low_temperature", e.low_temperature},
      {"high_temperature", e.high_temperature},
      {"sync_problem", e.sync_problem},
      {"can_blocked", e.can_blocked},
      {"ethernet_blocked", e.ethernet_blocked},
      {"bad_can_message", e.bad_can_message},
      {"check_ethernet_data", e.check_ethernet_data},
      {"bad_command", e.bad_command},
      {"memory_access_failure", e.memory_access_failure},
  };
  for (const auto& [name, raised_flag] : flags) {
    if (raised_flag) raised.push_back(name);
  }
  j["raised"] = std::move(raised);
  return j;
}

ordered_json to_json(const ib::IbeoCommandReply& r) {
  ordered_json j;
  j["type"] = "command_reply";
  put_header(j, r.header);
  j["command_id"] = r.command_id;
  j["failed"] = r.failed;
  if (r.has_parameter) {
    j["parameter_index"] = r.parameter_index;
    j["parameter_value"] = r.parameter_value;
  }
  if (r.has_status) {
    j["firmware_version"] = r.firmware_version;
    j["fpga_version"] = r.fpga_version;
    j["scanner_status"] = r.scanner_status;
    j["temperature_degc"] = round_to(r.temperature_degc, 100.0);
  }
  return j;
}

ordered_json to_json(const ib::ParseError& e) {
  return {{"type", "error"}, {"reason", e.reason}, {"offset", e.offset}};
}

class IbeoDecoder final : public StreamDecoder {
 public:
  void feed(std::span<const std::uint8_t> bytes, const JsonSink& emit) override {
    parser_.feed(bytes, [&](const auto& message) { emit(to_json(message)); });
  }
  [[nodiscard]] ParserCounters counters() const override { return parser_.counters(); }

 private:
  ib::IbeoParser parser_;
};

}  // namespace

std::unique_ptr<StreamDecoder> make_ibeo_decoder() {
  return std::make_unique<IbeoDecoder>();
}

}  // namespace fsae::drivers
