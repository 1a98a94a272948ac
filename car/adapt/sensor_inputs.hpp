#pragma once
// The drivers' IMU and lidar messages to the estimation library's inputs.
//
// Xsens: the sensor frame S is x forward, y left, z up as mounted on the car; R_LS rotates S to
// the local frame the device was told (NED, NWU or ENU). The filters want body FRD rates and
// specific force and a compass heading, so S's y and z change sign and the heading is taken
// from R_ENU,S. Pure, allocation-free.

#include <cstddef>
#include <span>

#include "drivers/ibeo/ibeo_messages.hpp"
#include "drivers/ibeo/ibeo_params.hpp"
#include "drivers/xsens/xsens_messages.hpp"
#include "estimation/eskf/eskf_types.hpp"
#include "estimation/objects/dynamic_fence_posts.hpp"
#include "estimation/road_edges/road_edges.hpp"

namespace fsae::car::adapt {

// False (and `out` untouched) when the sample carries no orientation, rates or acceleration.
[[nodiscard]] bool to_imu_input(const drivers::xsens::XsensData& data,
                                estimation::ImuInput& out) noexcept;

// Every scan point, in the lidar frame by the layer table. Returns the points written.
std::size_t to_lidar_points(const drivers::ibeo::IbeoScan& scan,
                            const drivers::ibeo::LayerTable& layers,
                            std::span<estimation::LidarScanPoint> out) noexcept;

// Every contour point of every object. Returns the points written.
std::size_t to_object_points(const drivers::ibeo::IbeoObjectList& objects,
                             std::span<estimation::ObjectPoint> out) noexcept;

}  // namespace fsae::car::adapt
