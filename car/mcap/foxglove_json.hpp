#pragma once
// Foxglove's well-known message schemas in their JSON encoding (docs.foxglove.dev, "message
// schemas"): the JSON Schema text each channel's Schema record carries, and the messages. Field
// names are Foxglove's, so Foxglove and Lichtblick draw them in their Map, 3D, Log and Plot
// panels. Times are {sec, nsec} of the run's CLOCK_MONOTONIC (what the run recorded). Pure:
// values in, text out.

#include <cstdint>
#include <span>
#include <string>

#include "drivers/ibeo/ibeo_params.hpp"
#include "msg/cycle_record.hpp"

namespace fsae::mcap {

enum class Schema : std::uint8_t {
  location_fix,     // foxglove.LocationFix
  pose_in_frame,    // foxglove.PoseInFrame
  geojson,          // foxglove.GeoJSON
  point_cloud,      // foxglove.PointCloud
  log,              // foxglove.Log
  cycle,            // fsae.Cycle: one control cycle's figures, for plots
  frame_transform,  // foxglove.FrameTransform
};
inline constexpr std::size_t kSchemaCount = 7;

[[nodiscard]] const char* schema_name(Schema s) noexcept;
[[nodiscard]] std::string schema_text(Schema s);  // a JSON Schema document

// foxglove.Log levels.
enum class LogLevel : std::uint8_t { debug = 1, info = 2, warning = 3, error = 4 };

struct Fix {
  double lat_deg = 0, lon_deg = 0, alt_m = 0;
  bool has_sigma = false;
  double sigma_m = 0;  // 1-sigma horizontal error
};

[[nodiscard]] std::string location_fix_json(std::int64_t t_ns, const char* frame_id,
                                            const Fix& fix);
// yaw_enu_rad: about up, from east, counter-clockwise.
[[nodiscard]] std::string pose_json(std::int64_t t_ns, const char* frame_id, double x_m, double y_m,
                                    double yaw_enu_rad);
// child in parent: translated, then turned by yaw about up.
[[nodiscard]] std::string frame_transform_json(std::int64_t t_ns, const char* parent,
                                               const char* child, double x_m, double y_m,
                                               double z_m, double yaw_rad);
[[nodiscard]] std::string geojson_json(const std::string& geojson);
[[nodiscard]] std::string log_json(std::int64_t t_ns, LogLevel level, const std::string& name,
                                   const std::string& message);
[[nodiscard]] std::string cycle_json(const msg::CycleRecord& c);

// A scan's points in the lidar frame: x, y, z, echo pulse width (float32), layer, echo (uint8);
// points of a layer the table has no angle for are left out and counted in `skipped`.
[[nodiscard]] std::string point_cloud_json(const drivers::ibeo::IbeoScan& scan,
                                           const drivers::ibeo::LayerTable& layers,
                                           std::uint64_t& skipped);

[[nodiscard]] std::string base64(std::span<const std::uint8_t> bytes);

}  // namespace fsae::mcap
