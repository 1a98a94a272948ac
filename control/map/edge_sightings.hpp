#pragma once
// Road edges the lidar saw ahead of the recording car, kept by where on the road they were
// seen until the waypoint there is recorded (control/map/recorder.hpp): the lidar sees the
// road's edges some 17-20 m ahead, not beside the car. Fixed capacity, allocation-free: the
// loop records.

#include <array>
#include <cstddef>
#include <cstdint>

#include "control/map/map_types.hpp"

namespace fsae::control::map {

enum class EdgeSide : std::uint8_t { left = 0, right = 1 };

class EdgeSightings {
 public:
  // Sightings of one side closer than this to the previous one are not kept, so the ring spans
  // at least kCapacity * kMinSpacing_m = 64 m of road, over three times the lidar's reach.
  static constexpr std::size_t kCapacity = 128;
  static constexpr double kMinSpacing_m = 0.5;

  void clear() noexcept;
  // An edge `distance_m` (in (0, kMaxEdgeDistance_m]) from the car's path at `spot`; others are
  // not kept.
  void add(EdgeSide side, const EnuPoint& spot, double distance_m) noexcept;
  // The distance of the kept sighting nearest `p` on that side, if within `radius_m`; else 0
  // (unknown).
  [[nodiscard]] double nearest(EdgeSide side, const EnuPoint& p, double radius_m) const noexcept;

 private:
  struct Sighting {
    EnuPoint spot;
    double distance_m;
  };
  struct Ring {
    std::array<Sighting, kCapacity> items{};
    std::size_t next = 0;
    std::size_t count = 0;
  };
  std::array<Ring, 2> rings_{};
};

}  // namespace fsae::control::map
