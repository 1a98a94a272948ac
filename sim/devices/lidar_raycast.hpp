#pragma once
// Ray casting of the Lux's four layers against a scenario's world: the track surface (crowned
// road, grass, curb steps) and box obstacles. Pure geometry; allocation only in the output
// vector, which the caller reuses.
//
// Layers follow the SICK convention (protocols.md §1.5): layer 0 lowest, elevations
// -1.2, -0.4, +0.4, +1.2 deg, tilted down by the mount pitch.

#include <cstdint>
#include <vector>

#include "sim/devices/lidar_params.hpp"
#include "sim/devices/noise.hpp"
#include "sim/scenario/scenario.hpp"

namespace fsae::sim {

enum class HitKind : std::uint8_t { road, grass, curb, ground, obstacle };

struct LidarHit {
  std::uint8_t layer = 0;
  double angle_rad = 0;  // lidar frame, + left
  double range_m = 0;
  HitKind kind = HitKind::road;
  int obstacle = -1;  // index into the scenario's obstacles
};

// The body's attitude as the truth (and so the IMU) has it: x forward, y left, z up,
// enu_from_body = Rz(yaw) Ry(pitch) Rx(roll). The lidar is bolted to the same body, so the
// roll and pitch the IMU reports on a cambered road tilt its scan planes too.
struct CarPose {
  double east_m = 0, north_m = 0, yaw_rad = 0;
  double pitch_rad = 0, roll_rad = 0;
};

// A body-frame vector in ENU: Rz(yaw) Ry(pitch) Rx(roll), as the IMU emulator's.
void body_to_enu(const CarPose& car, double bx, double by, double bz, double& e, double& n,
                 double& u);

inline constexpr int kLidarLayers = 4;
inline constexpr double kLayerElevationDeg[kLidarLayers] = {-1.2, -0.4, 0.4, 1.2};

class LidarRaycaster {
 public:
  LidarRaycaster(const LidarParams& params, const Track& track, std::vector<Obstacle> obstacles);

  // One scan from a car pose; resolution_deg is the horizontal step. Points beyond range or
  // with no surface are left out, as the sensor sends none.
  void scan(const CarPose& car, double resolution_deg, Rng& rng, std::vector<LidarHit>& out) const;

  // The lidar's origin in the datum ENU frame for a car pose.
  void origin(const CarPose& car, double& e, double& n, double& u) const;
  [[nodiscard]] const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  [[nodiscard]] const Track& track() const { return track_; }

 private:
  // Nearest hit along a ray from (e, n, u) with unit direction (de, dn, du); false if none.
  bool cast(double e, double n, double u, double de, double dn, double du, LidarHit& hit) const;

  LidarParams p_;
  const Track& track_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace fsae::sim
