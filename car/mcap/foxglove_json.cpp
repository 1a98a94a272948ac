#include "car/mcap/foxglove_json.hpp"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <numbers>
#include <vector>

namespace fsae::mcap {
namespace {

using ojson = nlohmann::ordered_json;

ojson time_of(std::int64_t t_ns) {
  const std::int64_t ns = t_ns < 0 ? 0 : t_ns;  // the monotonic clock is never negative
  return {{"sec", ns / 1'000'000'000}, {"nsec", ns % 1'000'000'000}};
}

// JSON Schema pieces, with Foxglove's field names and types.
ojson number() {
  return {{"type", "number"}};
}
// A number that is null where the car had none (a route term while no route is followed).
ojson number_or_null() {
  return {{"type", ojson::array({"number", "null"})}};
}
ojson or_null(double v) {
  return std::isnan(v) ? ojson(nullptr) : ojson(v);
}
ojson integer() {
  return {{"type", "integer"}};
}
ojson string_t() {
  return {{"type", "string"}};
}
ojson time_schema() {
  return {{"type", "object"},
          {"title", "time"},
          {"properties",
           {{"sec", {{"type", "integer"}, {"minimum", 0}}},
            {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}}};
}
ojson object(const char* title, ojson properties) {
  return {{"title", title}, {"type", "object"}, {"properties", std::move(properties)}};
}
ojson pose_schema() {
  return object("foxglove.Pose",
                {{"position",
                  object("foxglove.Vector3", {{"x", number()}, {"y", number()}, {"z", number()}})},
                 {"orientation",
                  object("foxglove.Quaternion",
                         {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}})}});
}
ojson yaw_quaternion(double yaw_rad) {
  return {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw_rad / 2)}, {"w", std::cos(yaw_rad / 2)}};
}
ojson pose_value(double x_m, double y_m, double yaw_rad) {
  return {{"position", {{"x", x_m}, {"y", y_m}, {"z", 0.0}}},
          {"orientation", yaw_quaternion(yaw_rad)}};
}

// foxglove.NumericType (PackedElementField.type).
constexpr int kUint8 = 1;
constexpr int kFloat32 = 7;
constexpr std::uint32_t kPointStride = 18;  // x y z width (4 float32), layer, echo (2 uint8)

constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

}  // namespace

const char* schema_name(Schema s) noexcept {
  switch (s) {
    case Schema::location_fix:
      return "foxglove.LocationFix";
    case Schema::pose_in_frame:
      return "foxglove.PoseInFrame";
    case Schema::geojson:
      return "foxglove.GeoJSON";
    case Schema::point_cloud:
      return "foxglove.PointCloud";
    case Schema::log:
      return "foxglove.Log";
    case Schema::frame_transform:
      return "foxglove.FrameTransform";
    case Schema::cycle:
      break;
  }
  return "fsae.Cycle";
}

std::string schema_text(Schema s) {
  ojson j;
  switch (s) {
    case Schema::location_fix:
      j = object(
          "foxglove.LocationFix",
          {{"timestamp", time_schema()},
           {"frame_id", string_t()},
           {"latitude", number()},
           {"longitude", number()},
           {"altitude", number()},
           {"position_covariance",
            {{"type", "array"}, {"items", number()}, {"minItems", 9}, {"maxItems", 9}}},
           {"position_covariance_type", {{"type", "integer"}, {"minimum", 0}, {"maximum", 3}}}});
      break;
    case Schema::pose_in_frame:
      j = object("foxglove.PoseInFrame",
                 {{"timestamp", time_schema()}, {"frame_id", string_t()}, {"pose", pose_schema()}});
      break;
    case Schema::geojson:
      j = object("foxglove.GeoJSON", {{"geojson", string_t()}});
      break;
    case Schema::point_cloud:
      j = object("foxglove.PointCloud",
                 {{"timestamp", time_schema()},
                  {"frame_id", string_t()},
                  {"pose", pose_schema()},
                  {"point_stride", integer()},
                  {"fields",
                   {{"type", "array"},
                    {"items",
                     object("foxglove.PackedElementField",
                            {{"name", string_t()}, {"offset", integer()}, {"type", integer()}})}}},
                  {"data", {{"type", "string"}, {"contentEncoding", "base64"}}}});
      break;
    case Schema::log:
      j = object("foxglove.Log", {{"timestamp", time_schema()},
                                  {"level", {{"type", "integer"}, {"minimum", 0}, {"maximum", 5}}},
                                  {"message", string_t()},
                                  {"name", string_t()},
                                  {"file", string_t()},
                                  {"line", integer()}});
      break;
    case Schema::frame_transform:
      j = object("foxglove.FrameTransform",
                 {{"timestamp", time_schema()},
                  {"parent_frame_id", string_t()},
                  {"child_frame_id", string_t()},
                  {"translation", pose_schema()["properties"]["position"]},
                  {"rotation", pose_schema()["properties"]["orientation"]}});
      break;
    case Schema::cycle:
      j = object("fsae.Cycle", {{"timestamp", time_schema()},
                                {"cycle", integer()},
                                {"wake_latency_us", number()},
                                {"compute_us", number()},
                                {"car_mode", integer()},
                                {"control_mode", integer()},
                                {"emergency_code", integer()},
                                {"steer_cmd", integer()},
                                {"throttle_cmd", integer()},
                                {"brake_cmd", integer()},
                                {"east_m", number()},
                                {"north_m", number()},
                                {"heading_rad", number()},
                                {"speed_mps", number()},
                                {"cross_track_m", number_or_null()},
                                {"heading_error_rad", number_or_null()}});
      break;
  }
  return j.dump();
}

std::string location_fix_json(std::int64_t t_ns, const char* frame_id, const Fix& fix) {
  // GST's sigma is of latitude and longitude; up is given the same (the antenna's vertical
  // error is larger, but the panels draw the horizontal ellipse only).
  const double v = fix.has_sigma ? fix.sigma_m * fix.sigma_m : 0.0;
  return ojson{{"timestamp", time_of(t_ns)},
               {"frame_id", frame_id},
               {"latitude", fix.lat_deg},
               {"longitude", fix.lon_deg},
               {"altitude", fix.alt_m},
               {"position_covariance", {v, 0.0, 0.0, 0.0, v, 0.0, 0.0, 0.0, v}},
               {"position_covariance_type", fix.has_sigma ? 2 : 0}}  // DIAGONAL_KNOWN, UNKNOWN
      .dump();
}

std::string pose_json(std::int64_t t_ns, const char* frame_id, double x_m, double y_m,
                      double yaw_enu_rad) {
  return ojson{{"timestamp", time_of(t_ns)},
               {"frame_id", frame_id},
               {"pose", pose_value(x_m, y_m, yaw_enu_rad)}}
      .dump();
}

std::string frame_transform_json(std::int64_t t_ns, const char* parent, const char* child,
                                 double x_m, double y_m, double z_m, double yaw_rad) {
  return ojson{{"timestamp", time_of(t_ns)},
               {"parent_frame_id", parent},
               {"child_frame_id", child},
               {"translation", {{"x", x_m}, {"y", y_m}, {"z", z_m}}},
               {"rotation", yaw_quaternion(yaw_rad)}}
      .dump();
}

std::string geojson_json(const std::string& geojson) {
  return ojson{{"geojson", geojson}}.dump();
}

std::string log_json(std::int64_t t_ns, LogLevel level, const std::string& name,
                     const std::string& message) {
  return ojson{{"timestamp", time_of(t_ns)},
               {"level", static_cast<int>(level)},
               {"message", message},
               {"name", name},
               {"file", ""},
               {"line", 0}}
      .dump();
}

std::string cycle_json(const msg::CycleRecord& c) {
  return ojson{{"timestamp", time_of(c.release_ns)},
               {"cycle", c.cycle},
               {"wake_latency_us", static_cast<double>(c.wake_ns - c.release_ns) * 1e-3},
               {"compute_us", static_cast<double>(c.compute_ns) * 1e-3},
               {"car_mode", c.car_mode},
               {"control_mode", c.control_mode},
               {"emergency_code", c.emergency_code},
               {"steer_cmd", c.command.steer_cmd},
               {"throttle_cmd", c.command.throttle_cmd},
               {"brake_cmd", c.command.brake_cmd},
               {"east_m", c.east_m},
               {"north_m", c.north_m},
               {"heading_rad", c.heading_rad},
               {"speed_mps", c.speed_mps},
               {"cross_track_m", or_null(c.cross_track_m)},
               {"heading_error_rad", or_null(c.heading_error_rad)}}
      .dump();
}

std::string point_cloud_json(const drivers::ibeo::IbeoScan& scan,
                             const drivers::ibeo::LayerTable& layers, std::uint64_t& skipped) {
  std::vector<std::uint8_t> data;
  data.reserve(static_cast<std::size_t>(scan.point_count) * kPointStride);
  for (std::uint32_t k = 0; k < scan.point_count; ++k) {
    const drivers::ibeo::IbeoScanPoint& p = scan.points[k];
    drivers::ibeo::LidarPoint xyz;
    if (!drivers::ibeo::to_lidar_xyz(p, layers, xyz)) {
      ++skipped;
      continue;
    }
    const float f[4] = {xyz.x_m, xyz.y_m, xyz.z_m, p.echo_pulse_width_m};
    const std::size_t at = data.size();
    data.resize(at + kPointStride);
    std::memcpy(data.data() + at, f, sizeof f);  // little-endian host (x86-64, aarch64)
    data[at + 16] = p.layer;
    data[at + 17] = p.echo;
  }
  const ojson fields =
      ojson::array({{{"name", "x"}, {"offset", 0}, {"type", kFloat32}},
                    {{"name", "y"}, {"offset", 4}, {"type", kFloat32}},
                    {{"name", "z"}, {"offset", 8}, {"type", kFloat32}},
                    {{"name", "echo_pulse_width_m"}, {"offset", 12}, {"type", kFloat32}},
                    {{"name", "layer"}, {"offset", 16}, {"type", kUint8}},
                    {{"name", "echo"}, {"offset", 17}, {"type", kUint8}}});
  // "data" goes last and is spliced in: base64 needs no escaping, and running a scan's ~20 kB
  // of it through the serializer's escaper was a quarter of the export's time (perf, 2026-12-20).
  std::string text = ojson{{"timestamp", time_of(scan.rx_time_ns)},
                           {"frame_id", "lidar"},
                           {"pose", pose_value(0, 0, 0)},
                           {"point_stride", kPointStride},
                           {"fields", fields},
                           {"data", ""}}
                         .dump();
  text.resize(text.size() - 2);  // the closing quote of "" and the brace
  text += base64(data);
  text += "\"}";
  return text;
}

std::string base64(std::span<const std::uint8_t> bytes) {
  std::string out((bytes.size() + 2) / 3 * 4, '=');
  char* o = out.data();
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3, o += 4) {
    const std::uint32_t v = static_cast<std::uint32_t>(bytes[i]) << 16 |
                            static_cast<std::uint32_t>(bytes[i + 1]) << 8 | bytes[i + 2];
    o[0] = kBase64[v >> 18];
    o[1] = kBase64[(v >> 12) & 0x3FU];
    o[2] = kBase64[(v >> 6) & 0x3FU];
    o[3] = kBase64[v & 0x3FU];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t v = static_cast<std::uint32_t>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<std::uint32_t>(bytes[i + 1]) << 8;
    o[0] = kBase64[v >> 18];
    o[1] = kBase64[(v >> 12) & 0x3FU];
    if (rest == 2) o[2] = kBase64[(v >> 6) & 0x3FU];
  }
  return out;
}

}  // namespace fsae::mcap
