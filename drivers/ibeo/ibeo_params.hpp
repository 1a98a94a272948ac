#pragma once
// The [drivers.ibeo] parameters and the lidar-frame geometry built from them.

#include <array>
#include <cstdint>
#include <string>

#include "config/params.hpp"
#include "drivers/ibeo/ibeo_messages.hpp"

namespace fsae::drivers::ibeo {

struct IbeoParams {
  std::string host;
  int port;
  // Elevation of each layer's beam centre, up positive. The sources disagree (protocols.md §1.5);
  // the defaults are SICK's libsick_ldmrs convention, layer 0 lowest.
  double layer0_elevation_deg;
  double layer1_elevation_deg;
  double layer2_elevation_deg;
  double layer3_elevation_deg;
  int64_t max_payload_bytes;
  double scan_frequency_hz;  // 12.5, 25 or 50: set at start-up
  double reply_timeout_s;
  int attempts;
};

// Throws std::invalid_argument naming the key when a value is in range but not one the Lux
// takes (a scan frequency other than 12.5, 25 or 50 Hz).
void check_ibeo_params(const IbeoParams& params);

// Declared once; the defaults come from here.
const config::Section<IbeoParams>& ibeo_section();

// Per-layer elevation sines and cosines, computed once from the parameters (not per point).
struct LayerTable {
  static constexpr std::size_t kLayers = 4;
  std::array<float, kLayers> elevation_rad{};
  std::array<float, kLayers> cos_elevation{};
  std::array<float, kLayers> sin_elevation{};
};

[[nodiscard]] LayerTable make_layer_table(const IbeoParams& params);

struct LidarPoint {
  float x_m = 0;  // forward
  float y_m = 0;  // left
  float z_m = 0;  // up
};

// x = d·cos(v)·cos(h), y = d·cos(v)·sin(h), z = d·sin(v) (protocols.md §1.5, libsick), in the
// lidar frame (sensor mounting not applied). Returns false, leaving `out` unchanged, for a layer
// number the table has no angle for (the Lux has 4; the 8-layer LD-MRS uses more).
[[nodiscard]] bool to_lidar_xyz(const IbeoScanPoint& point, const LayerTable& table,
                                LidarPoint& out) noexcept;

}  // namespace fsae::drivers::ibeo
