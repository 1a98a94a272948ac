#include "drivers/ibeo/ibeo_params.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "drivers/ibeo/ibeo_parser.hpp"

namespace fsae::drivers::ibeo {

const config::Section<IbeoParams>& ibeo_section() {
  using P = IbeoParams;
  static const config::Section<P> section{
      "drivers.ibeo",
      {
          // 192.168.0.1 is the factory address (SICK LD-MRS manual); the UWA car used 192.168.2.4.
          config::text("host", &P::host, "192.168.0.1", {},
                       "IPv4 address or host name of the Lux (it is the TCP server)"),
          config::integer("port", &P::port, "", 1, 65535, 12002,
                          "TCP port of the Lux data stream (12002 in the SDK and SICK manual)"),
          // ±0.4° and ±1.2°: four beams 0.8° apart over a 3.2° aperture (protocols.md §1.5).
          // Limits of ±10° admit the UWA car's measured pitches (+2.9 … −0.29°) with room left.
          config::real("layer0_elevation_deg", &P::layer0_elevation_deg, "deg", -10.0, 10.0, -1.2,
                       "Elevation of layer 0's beam, up positive"),
          config::real("layer1_elevation_deg", &P::layer1_elevation_deg, "deg", -10.0, 10.0, -0.4,
                       "Elevation of layer 1's beam, up positive"),
          config::real("layer2_elevation_deg", &P::layer2_elevation_deg, "deg", -10.0, 10.0, 0.4,
                       "Elevation of layer 2's beam, up positive"),
          config::real("layer3_elevation_deg", &P::layer3_elevation_deg, "deg", -10.0, 10.0, 1.2,
                       "Elevation of layer 3's beam, up positive"),
          // 655,394 bytes is the largest scan the u16 point count allows (44 + 10 x 65535).
          config::integer("max_payload_bytes", &P::max_payload_bytes, "bytes", 1024, 1048576,
                          static_cast<int64_t>(kDefaultMaxPayloadBytes),
                          "Largest payload buffered; longer frames are counted and skipped"),
          // The Lux takes these three only (protocols.md §1.7); check_ibeo_params() says so.
          config::real("scan_frequency_hz", &P::scan_frequency_hz, "Hz", 12.5, 50.0, 12.5,
                       "Scan frequency set at start-up: 12.5, 25 or 50"),
          config::real("reply_timeout_s", &P::reply_timeout_s, "s", 0.01, 10.0, 0.5,
                       "Wait for the reply to each start-up command"),
          config::integer("attempts", &P::attempts, "", 1, 10, 3,
                          "Sends of each start-up command before the lidar is declared silent"),
      }};
  return section;
}

void check_ibeo_params(const IbeoParams& params) {
  const double f = params.scan_frequency_hz;
  if (f != 12.5 && f != 25.0 && f != 50.0) {
    throw std::invalid_argument("drivers.ibeo.scan_frequency_hz = " + std::to_string(f) +
                                ": the Lux scans at 12.5, 25 or 50 Hz only");
  }
}

LayerTable make_layer_table(const IbeoParams& params) {
  const double deg[LayerTable::kLayers] = {params.layer0_elevation_deg, params.layer1_elevation_deg,
                                           params.layer2_elevation_deg,
                                           params.layer3_elevation_deg};
  LayerTable t;
  for (std::size_t i = 0; i < LayerTable::kLayers; ++i) {
    const double rad = deg[i] * std::numbers::pi / 180.0;
    t.elevation_rad[i] = static_cast<float>(rad);
    t.cos_elevation[i] = static_cast<float>(std::cos(rad));
    t.sin_elevation[i] = static_cast<float>(std::sin(rad));
  }
  return t;
}

bool to_lidar_xyz(const IbeoScanPoint& point, const LayerTable& table, LidarPoint& out) noexcept {
  if (point.layer >= LayerTable::kLayers) return false;
  const float planar_m = point.range_m * table.cos_elevation[point.layer];
  out.x_m = planar_m * std::cos(point.angle_rad);
  out.y_m = planar_m * std::sin(point.angle_rad);
  out.z_m = point.range_m * table.sin_elevation[point.layer];
  return true;
}

}  // namespace fsae::drivers::ibeo
