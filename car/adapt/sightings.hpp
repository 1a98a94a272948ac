#pragma once
// From the estimate to the map: the run's ENU frame (where the ESKF works, datum fixed at
// start-up) to the loaded map's (its datum is where its recording started), and the IBEO's
// objects placed in the map frame by the fused pose at the time the lidar saw them. Pure,
// allocation-free.

#include <cstddef>
#include <cstdint>
#include <span>

#include "control/map/geo.hpp"
#include "control/map/map_types.hpp"
#include "drivers/ibeo/ibeo_messages.hpp"
#include "estimation/eskf/eskf_types.hpp"
#include "estimation/frames/geo_frame.hpp"

namespace fsae::car::adapt {

struct MapFrames {
  estimation::GeoFrame run;
  control::map::LocalFrame map;
  [[nodiscard]] control::map::EnuPoint to_map(double east_m, double north_m) const {
    const estimation::Geodetic g = run.to_geodetic({east_m, north_m, 0});
    return map.to_enu({g.lat_deg, g.lon_deg});
  }
};

// The fused pose carried back from the estimate at `e.time_ns` to when the lidar saw the
// objects (its scan's start plus the first object's relative time, on the IBEO's UTC clock), so
// a sighting is placed where the car was, not ~40 ms further on (0.4 m at 10 m/s).
struct SightingPose {
  control::map::EnuPoint at;  // the estimate's reference point (the antenna), map frame
  double heading_rad;
};
[[nodiscard]] SightingPose pose_at_sighting(const estimation::NavEstimate& e,
                                            const MapFrames& frames,
                                            const drivers::ibeo::IbeoObjectList& list,
                                            std::int64_t utc_at_zero_ns);

// The objects' reference points within max_range_m of the lidar, in the map frame, placed by
// the pose (the lidar lidar_forward_m ahead of and lidar_left_m left of the reference point).
// Returns how many were written to `out`.
std::size_t place_objects(const drivers::ibeo::IbeoObjectList& list, const SightingPose& pose,
                          double lidar_forward_m, double lidar_left_m, double max_range_m,
                          std::span<control::map::EnuPoint> out) noexcept;

}  // namespace fsae::car::adapt
