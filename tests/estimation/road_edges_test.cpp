// Road edges from synthetic 4-layer scans, ray cast here against a road with cross-fall and
// grassed or curbed edges (written independently of the detector): edges found within a few
// centimetres, roll compensated, the next layer used when the lowest has no points, a spurious
// break skipped in favour of the tracked edge, and staleness.
#include "estimation/road_edges/road_edges.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "estimation/angles.hpp"

namespace fsae::estimation {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// About N(0, 1), from a hash of the tuft's index (the sum of three uniforms, rescaled).
double tuft_noise(long long tuft) {
  double sum = 0;
  auto x = static_cast<std::uint64_t>(tuft) * 0x9E3779B97F4A7C15ULL;
  for (int k = 0; k < 3; ++k) {
    x ^= x >> 31;
    x *= 0xBF58476D1CE4E5B9ULL;
    x ^= x >> 27;
    sum += static_cast<double>(x >> 11) * 0x1.0p-53;
  }
  return (sum - 1.5) * 2.0;  // variance of three uniforms is 1/4
}

struct Road {
  double left_edge_m = 3.5;   // lateral, left positive
  double right_edge_m = 3.0;  // distance to the right
  double cross_fall = 0.02;   // the surface falls 2 % from the crown to each side
  double crown_m = 0;         // the crown's lateral position (in a bend it runs beside the car)
  bool curbs = false;         // 0.12 m curbs, else grass
  double grass_rough_m = 0.03;
  // A patch of broken surface across [patch_from_m, patch_to_m] on the left (a pothole).
  double patch_from_m = 0, patch_to_m = 0;

  [[nodiscard]] double height(double lateral) const {
    const double d = std::fabs(lateral);
    const double edge = lateral >= 0 ? left_edge_m : right_edge_m;
    if (lateral > patch_from_m && lateral < patch_to_m) return -0.1;
    if (d <= edge) return -cross_fall * std::fabs(lateral - crown_m);
    const double base = -cross_fall * std::fabs(std::copysign(edge, lateral) - crown_m);
    if (curbs) return base + 0.12;
    // Grass: random tufts 2 cm wide (seeded by the tuft's index, so a ray sees one surface).
    return base + grass_rough_m * tuft_noise(std::llround(lateral / 0.02));
  }
};

// The lidar 1.2 m above the road centre, tilted down by the mount and rolled by the car; layers
// at -1.2, -0.4, 0.4, 1.2 deg; 0.25 deg steps over +-40 deg; 2 cm range noise.
std::vector<LidarScanPoint> cast(const Road& road, double mount_pitch_deg, double roll_rad,
                                 bool drop_layer0 = false) {
  std::vector<LidarScanPoint> pts;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0, 0.02);
  const double layers[4] = {-1.2, -0.4, 0.4, 1.2};
  const double down = mount_pitch_deg * kDegToRad;
  for (std::uint8_t layer = 0; layer < 4; ++layer) {
    if (drop_layer0 && layer == 0) continue;
    for (double h_deg = 40; h_deg >= -40; h_deg -= 0.25) {
      const double v = layers[layer] * kDegToRad, h = h_deg * kDegToRad;
      // Direction in the lidar frame, then into the level frame: Ry(down), then Rx(roll).
      const double dx = std::cos(v) * std::cos(h), dy = std::cos(v) * std::sin(h), dz = std::sin(v);
      const double z1 = -std::sin(down) * dx + std::cos(down) * dz;
      const double y2 = std::cos(roll_rad) * dy - std::sin(roll_rad) * z1;
      const double z2 = std::sin(roll_rad) * dy + std::cos(roll_rad) * z1;
      double prev_t = 0;
      for (double t = 0.5; t < 40; t += 0.01) {
        const double z = 1.2 + t * z2;
        if (z <= road.height(t * y2)) {
          const double range = 0.5 * (t + prev_t) + noise(rng);
          pts.push_back({static_cast<float>(range * dx), static_cast<float>(range * dy),
                         static_cast<float>(range * dz), layer, 0});
          break;
        }
        prev_t = t;
      }
    }
  }
  return pts;
}

RoadEdgeParams params() {
  return road_edge_section().defaults();  // mount pitch 4 deg, as the scans are cast
}

RoadEdges detect(RoadEdgeDetector& d, const Road& road, std::int64_t t, double roll = 0,
                 bool drop0 = false) {
  const auto pts = cast(road, 4.0, roll, drop0);
  RoadScanInput in;
  in.time_ns = t;
  in.vehicle_roll_rad = roll;
  in.points = pts;
  return d.on_scan(in);
}

TEST(RoadEdges, GrassedEdgesAreFoundWithinCentimetres) {
  RoadEdgeDetector d(params());
  const Road road;
  const RoadEdges e = detect(d, road, 0);
  ASSERT_TRUE(e.left.detected_this_scan);
  ASSERT_TRUE(e.right.detected_this_scan);
  EXPECT_NEAR(e.left.distance_m, 3.5, 0.08);
  EXPECT_NEAR(e.right.distance_m, 3.0, 0.08);
  EXPECT_EQ(e.left.layer, 0) << "the lowest layer is used when it can be";
  EXPECT_FALSE(e.left.stale);
}

TEST(RoadEdges, CurbedEdgesAreFoundWithinCentimetres) {
  RoadEdgeDetector d(params());
  Road road;
  road.curbs = true;
  const RoadEdges e = detect(d, road, 0);
  ASSERT_TRUE(e.left.detected_this_scan && e.right.detected_this_scan);
  EXPECT_NEAR(e.left.distance_m, 3.5, 0.08);
  EXPECT_NEAR(e.right.distance_m, 3.0, 0.08);
}

TEST(RoadEdges, ACrownBesideTheCarIsAFoldNotAnEdge) {
  // In a bend the scan line crosses the crown away from the centre: growing left from the seed
  // meets the fall beyond the crown, which stays as smooth as road on its new slope.
  RoadEdgeDetector d(params());
  Road road;
  road.crown_m = 1.2;
  road.curbs = true;
  const RoadEdges e = detect(d, road, 0);
  ASSERT_TRUE(e.left.detected_this_scan && e.right.detected_this_scan);
  EXPECT_NEAR(e.left.distance_m, 3.5, 0.08);
  EXPECT_NEAR(e.right.distance_m, 3.0, 0.08);
}

TEST(RoadEdges, VehicleRollIsCompensated) {
  // 3 deg of roll moves the ground points 1.2 m x sin 3 deg = 6 cm sideways if ignored.
  const Road road;
  RoadEdgeDetector compensated(params());
  const RoadEdges e = detect(compensated, road, 0, 3.0 * kDegToRad);
  ASSERT_TRUE(e.left.detected_this_scan && e.right.detected_this_scan);
  EXPECT_NEAR(e.left.distance_m, 3.5, 0.08);
  EXPECT_NEAR(e.right.distance_m, 3.0, 0.08);
  // The same scan taken as level: the points land on the wrong side of the edge by centimetres.
  RoadEdgeDetector ignoring(params());
  const auto pts = cast(road, 4.0, 3.0 * kDegToRad);
  RoadScanInput level;
  level.points = pts;
  const RoadEdges w = ignoring.on_scan(level);
  const double err_comp = std::fabs(e.left.distance_m - 3.5) + std::fabs(e.right.distance_m - 3.0);
  const double err_level = std::fabs(w.left.distance_m - 3.5) + std::fabs(w.right.distance_m - 3.0);
  EXPECT_LT(err_comp + 0.05, err_level) << "compensated " << err_comp << ", level " << err_level;
}

TEST(RoadEdges, NextLayerIsUsedWhenTheLowestHasNoPoints) {
  RoadEdgeDetector d(params());
  const RoadEdges e = detect(d, Road{}, 0, 0, true);
  ASSERT_TRUE(e.left.detected_this_scan);
  EXPECT_EQ(e.left.layer, 1);
  EXPECT_NEAR(e.left.distance_m, 3.5, 0.1);
}

TEST(RoadEdges, APotholeIsNotTheEdgeBecauseTheRoadResumesBeyondIt) {
  RoadEdgeDetector d(params());
  Road road;
  for (int i = 0; i < 5; ++i) (void)detect(d, road, i * 80 * kMs);  // track the 3.5 m edge
  road.patch_from_m = 1.5;  // a pothole at 1.5-1.8 m on the left: a break, then road again
  road.patch_to_m = 1.8;
  const RoadEdges e = detect(d, road, 400 * kMs);
  EXPECT_NEAR(e.left.distance_m, 3.5, 0.1) << "the pothole is not the edge";

  // With no track yet, the road resuming beyond the pothole is what tells it from the edge.
  RoadEdgeDetector fresh(params());
  const RoadEdges first = detect(fresh, road, 0);
  EXPECT_NEAR(first.left.distance_m, 3.5, 0.1);
}

TEST(RoadEdges, OnlyAgreeingDetectionsFarFromTheTrackRestartIt) {
  const RoadEdgeParams p = params();
  ASSERT_EQ(p.reacquire_scans, 4) << "the sequences below are written for 4";
  RoadEdgeDetector d(p);
  Road road;
  std::int64_t t = 0;
  for (int i = 0; i < 5; ++i, t += 80 * kMs) (void)detect(d, road, t);  // track 3.5 m
  // Far from the track and from each other (a bin on the verge, grass read late): 6 scans,
  // more than reacquire_scans, none restarts the track.
  for (int i = 0; i < 6; ++i, t += 80 * kMs) {
    road.left_edge_m = i % 2 == 0 ? 4.5 : 5.3;
    const RoadEdges e = detect(d, road, t);
    EXPECT_FALSE(e.left.detected_this_scan) << "scan " << i;
    EXPECT_NEAR(e.left.distance_m, 3.5, 0.1) << "scan " << i;
  }
  // The road really widens: agreeing detections take the track there within reacquire_scans
  // and one (by a restart, or by the gate that has widened while nothing was fused).
  road.left_edge_m = 4.5;
  RoadEdges e;
  for (int i = 0; i < 5; ++i, t += 80 * kMs) e = detect(d, road, t);
  EXPECT_TRUE(e.left.detected_this_scan);
  EXPECT_NEAR(e.left.distance_m, 4.5, 0.08);
}

TEST(RoadEdges, EdgeGoesStaleWhenNotSeenForStaleAfterS) {
  RoadEdgeDetector d(params());
  (void)detect(d, Road{}, 0);
  EXPECT_FALSE(d.estimate(500 * kMs).left.stale) << "0.5 s: at the limit";
  EXPECT_TRUE(d.estimate(501 * kMs).left.stale);
  RoadScanInput empty;
  empty.time_ns = 600 * kMs;
  const RoadEdges e = d.on_scan(empty);
  EXPECT_FALSE(e.left.detected_this_scan);
  EXPECT_TRUE(e.left.stale);
  EXPECT_GT(e.left.sigma_m, 0.05) << "the prior widens while nothing is seen";
}

}  // namespace
}  // namespace fsae::estimation
