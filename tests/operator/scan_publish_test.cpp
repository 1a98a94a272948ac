// The live view's scan as the loop builds it (car/app/scan_publish.hpp): thinned evenly to at
// most ScanSnapshot::kMaxPoints (1024, written again here), every point kept below that, and
// placed in ENU at the lidar's mount on the car's pose and compass heading.
#include "car/app/scan_publish.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <vector>

namespace fsae::car {
namespace {

TEST(ScanPublish, ThinsToTheCapAndPlacesPointsAtThePose) {
  msg::VehicleState state{};
  state.east_m = 10;
  state.north_m = 20;
  state.heading_rad = std::numbers::pi / 2;  // facing east
  state.stamp_ns = 123;
  state.left_edge_m = 2.5;
  state.right_edge_m = -1;
  auto out = std::make_unique<msg::ScanSnapshot>();
  std::vector<estimation::LidarScanPoint> pts(1024);
  pts[0].x_m = 3;  // 3 m ahead: east of the car
  pts[1].y_m = 2;  // 2 m to the left: north of a car facing east
  // The lidar 1.5 m ahead of and 0.25 m left of the antenna the pose is of.
  fill_scan_snapshot(pts, state, {1.5, 0.25}, 7, *out);
  EXPECT_EQ(out->count, 1024U) << "at the cap every point is kept";
  EXPECT_NEAR(out->east_m[0], 14.5, 1e-5);
  EXPECT_NEAR(out->north_m[0], 20.25, 1e-5);
  EXPECT_NEAR(out->east_m[1], 11.5, 1e-5);
  EXPECT_NEAR(out->north_m[1], 22.25, 1e-5);
  EXPECT_EQ(out->scans, 7U);
  EXPECT_EQ(out->stamp_ns, 123);
  EXPECT_EQ(out->left_edge_m, 2.5);
  pts.resize(1025);
  fill_scan_snapshot(pts, state, {}, 8, *out);
  EXPECT_EQ(out->count, 513U) << "one over the cap: every second point";
  EXPECT_EQ(out->total_points, 1025U);
  fill_scan_snapshot({}, state, {}, 9, *out);
  EXPECT_EQ(out->count, 0U);
}

}  // namespace
}  // namespace fsae::car
