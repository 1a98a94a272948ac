#pragma once
// fsae-bench-drive's lidar landmarks: the IBEO's object centres placed in the map frame by the
// fused pose at the time the lidar saw them.

#include <cstdint>
#include <vector>

#include "control/map/geo.hpp"
#include "control/map/map_types.hpp"
#include "drivers/ibeo/ibeo_messages.hpp"
#include "estimation/eskf/eskf_types.hpp"
#include "estimation/frames/geo_frame.hpp"

namespace fsae::bench {

namespace cm = control::map;

// The scenario's datum frame and the map's (its datum is where recording started).
struct Frames {
  estimation::GeoFrame scenario;
  cm::LocalFrame map;
  [[nodiscard]] cm::EnuPoint to_map(double east_m, double north_m) const {
    const estimation::Geodetic g = scenario.to_geodetic({east_m, north_m, 0});
    return map.to_enu({g.lat_deg, g.lon_deg});
  }
};

// Sightings further than this are not used: a heading error of 0.5 deg already moves a cone at
// 15 m by 0.13 m (estimation/objects uses 15 m for its posts too).
constexpr double kLandmarkRangeM = 15.0;

// The IBEO's objects (cones here) in the map frame, placed by the fused pose at `at` (the
// estimate's reference point, the lidar mount_forward_m ahead of it on the car's axis).
void place_objects(const drivers::ibeo::IbeoObjectList& list, const cm::EnuPoint& at,
                   double heading_rad, double mount_forward_m, double max_range_m,
                   std::vector<cm::EnuPoint>& out);

// The fused pose carried back from the estimate at `e.time_ns` to when the lidar saw the
// objects (its scan's start plus the object's relative time, on the IBEO's UTC clock), so a
// sighting is placed where the car was, not ~40 ms further on (0.4 m at 10 m/s).
struct SightingPose {
  cm::EnuPoint at;
  double heading_rad;
};
[[nodiscard]] SightingPose pose_at_sighting(const estimation::NavEstimate& e, const Frames& frames,
                                            const drivers::ibeo::IbeoObjectList& list,
                                            std::int64_t utc_at_zero_ns);

}  // namespace fsae::bench
