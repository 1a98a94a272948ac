#include "control/localisation/landmark_offset.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace fsae::control::localisation {
namespace {

using map::EnuPoint;

// gate 2 m, sighting sigma 0.2 m, drift time 120 s, max offset 5 m.
constexpr LandmarkOffsetConfig kC{2.0, 0.2, 120.0, 5.0};

// Two cones across a 4.6 m track and one further on, as recorded.
constexpr std::array<EnuPoint, 3> kCones{{{-2.3, 20}, {2.3, 20}, {0, 40}}};

std::vector<EnuPoint> seen_with_drift(double de, double dn) {
  std::vector<EnuPoint> v;
  for (const EnuPoint& c : kCones) v.push_back({c.east_m - de, c.north_m - dn});
  return v;
}

TEST(ControlLandmarkOffset, AConsumerGpsDriftIsMeasuredFromTheRecordedCones) {
  LandmarkOffsetState s;
  const auto seen = seen_with_drift(0.8, -0.5);
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(landmark_offset_update(kC, s, kCones, seen, 2.0, k * 80'000'000LL), 3U);
  }
  EXPECT_NEAR(s.offset.east_m, 0.8, 0.01);
  EXPECT_NEAR(s.offset.north_m, -0.5, 0.01);
  EXPECT_EQ(s.matched, 30U);
}

// With RTK the fused position is better than a sighting: the cones must not drag it about.
TEST(ControlLandmarkOffset, WithAPreciseGpsTheSightingsHardlyMoveIt) {
  LandmarkOffsetState s;
  const auto seen = seen_with_drift(0.3, 0.0);  // sighting errors, not drift
  for (int k = 0; k < 10; ++k) {
    (void)landmark_offset_update(kC, s, kCones, seen, 0.01, k * 80'000'000LL);
  }
  // After ten scans a seventh of the way, at most.
  EXPECT_LT(std::fabs(s.offset.east_m), 0.045);
  // However long it goes on: never beyond three sigma of the difference of two GPS errors
  // (3 sqrt(2) 0.01 m, written again here).
  for (int k = 10; k < 2000; ++k) {
    (void)landmark_offset_update(kC, s, kCones, seen, 0.01, k * 80'000'000LL);
  }
  EXPECT_LE(std::fabs(s.offset.east_m), 3 * std::sqrt(2.0) * 0.01 + 1e-12);
  EXPECT_GT(std::fabs(s.offset.east_m), 0.04) << "the bound is what holds it";
}

TEST(ControlLandmarkOffset, GateAndLimits) {
  // Just inside and just outside the 2 m gate (written again here), from the cone at (0, 40).
  LandmarkOffsetState in;
  const std::array<EnuPoint, 1> inside{{{0, 40 - 1.99}}};
  EXPECT_EQ(landmark_offset_update(kC, in, kCones, inside, 2.0, 0), 1U);
  LandmarkOffsetState out;
  const std::array<EnuPoint, 1> outside{{{0, 40 - 2.01}}};
  EXPECT_EQ(landmark_offset_update(kC, out, kCones, outside, 2.0, 0), 0U);
  EXPECT_EQ(out.unmatched, 1U);
  // The nearest cone is the one matched: 1.0 m right of the left cone is 3.6 m from the right
  // (both within a 5 m gate).
  LandmarkOffsetConfig wide = kC;
  wide.gate_m = 5.0;
  LandmarkOffsetState near;
  const std::array<EnuPoint, 1> by_left{{{-1.3, 20}}};
  (void)landmark_offset_update(wide, near, kCones, by_left, 100.0, 0);
  EXPECT_NEAR(near.offset.east_m, -1.0, 1e-5);
  // A measured offset beyond max_offset_m (5 m) is refused, one under it is not: the gate is
  // applied around the current offset, so walk it out in steps first.
  LandmarkOffsetState far;
  far.offset = {4.0, 0.0};
  far.last_ns = 0;
  far.variance_m2 = 100.0;
  const std::array<EnuPoint, 1> beyond{{{0 - 5.01, 40}}}, under{{{0 - 4.99, 40}}};
  EXPECT_EQ(landmark_offset_update(kC, far, kCones, beyond, 100.0, 1), 0U);
  EXPECT_EQ(far.refused, 1U);
  EXPECT_EQ(landmark_offset_update(kC, far, kCones, under, 100.0, 2), 1U);
  // A non-finite sigma is no measurement.
  EXPECT_EQ(landmark_offset_update(kC, far, kCones, under, NAN, 3), 0U);
}

}  // namespace
}  // namespace fsae::control::localisation
