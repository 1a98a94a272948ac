// The edge's change point (change_point.hpp) on synthetic cross profiles: asphalt with the
// sensor's millimetres of height noise, then a verge that differs in level, slope or only in
// roughness. The split is expected where the profile was made to change.
#include "estimation/road_edges/change_point.hpp"

#include <gtest/gtest.h>

#include <random>

namespace fsae::estimation {
namespace {

constexpr double kSpacingM = 0.06;  // 0.25 deg at 14 m
constexpr double kRoadSigmaM = 0.003;
constexpr double kFloorM = 0.007 / 4;  // the detector's break_residual_m / break_sigmas

struct Profile {
  std::array<double, kMaxChangePointRun> x{}, y{};
  std::size_t n = 0;
};

// `road` points on a 2 % fall, then `verge` points of level offset, slope and roughness.
Profile make(std::size_t road, std::size_t verge, double offset_m, double slope, double rough_m,
             unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> road_noise(0, kRoadSigmaM), verge_noise(0, rough_m);
  Profile p;
  for (std::size_t i = 0; i < road + verge; ++i) {
    const double x = 2.0 + kSpacingM * static_cast<double>(i);
    const double edge_x = 2.0 + kSpacingM * (static_cast<double>(road) - 0.5);
    p.x[i] = x;
    p.y[i] = i < road ? -0.02 * x + road_noise(rng)
                      : -0.02 * edge_x + offset_m + slope * (x - edge_x) + verge_noise(rng);
  }
  p.n = road + verge;
  return p;
}

std::size_t split(const Profile& p) {
  return most_likely_split(p.x, p.y, p.n, 0, p.n, 4, kFloorM);
}

TEST(ChangePoint, ACurbStepIsSplitAtTheStep) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Profile p = make(24, 12, 0.12, 0.0, kRoadSigmaM, seed);
    EXPECT_EQ(split(p), 24u) << "seed " << seed;
  }
}

TEST(ChangePoint, GrassAtTheRoadsLevelIsSplitWhereItsRoughnessBegins) {
  // No step and no slope of its own: only the scatter changes (1.5 cm against 3 mm), which no
  // residual threshold sees until a point happens to stray.
  int within_two_points = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Profile p = make(24, 12, 0.0, 0.02, 0.015, seed);
    const auto k = static_cast<long>(split(p));
    if (std::labs(k - 24) <= 2) ++within_two_points;
  }
  // Roughness alone is weaker evidence than a step: within 12 cm in 18 of 20 profiles.
  EXPECT_GE(within_two_points, 18);
}

TEST(ChangePoint, ASmoothVergeTurningAwayIsSplitAtTheKink) {
  // As smooth as the road but 15 % steeper: the two lines meet at the edge.
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const Profile p = make(24, 12, 0.0, 0.13, kRoadSigmaM, seed);
    const auto k = static_cast<long>(split(p));
    EXPECT_LE(std::labs(k - 24), 1) << "seed " << seed << ": split at " << k;
  }
}

TEST(ChangePoint, SplitsStayInTheAllowedRangeAndKeepMinPartPoints) {
  const Profile p = make(24, 12, 0.12, 0.0, kRoadSigmaM, 3);
  EXPECT_EQ(most_likely_split(p.x, p.y, p.n, 0, 20, 4, kFloorM), 20u)
      << "k_max caps the split (the edge lies at or inwards of the break)";
  const std::size_t k = most_likely_split(p.x, p.y, p.n, 30, p.n, 4, kFloorM);
  EXPECT_GE(k, 30u) << "k_min";
  EXPECT_LE(k, 32u) << "min_part: at most n - 4";
  EXPECT_EQ(most_likely_split(p.x, p.y, 3, 0, 3, 4, kFloorM), 3u) << "too few points: none";
  EXPECT_EQ(most_likely_split(p.x, p.y, 7, 0, 7, 4, kFloorM), 7u)
      << "7 points cannot keep 4 on each side";
  EXPECT_EQ(most_likely_split(p.x, p.y, 8, 0, 8, 4, kFloorM), 4u) << "8 points: only k = 4";
}

}  // namespace
}  // namespace fsae::estimation
