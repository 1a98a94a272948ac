// Objects into the map as dynamic fence posts: the rotation by a heading in radians with the
// right lateral sign (the original got both wrong), de-duplication, range, ageing, capacity.
#include <gtest/gtest.h>

#include <vector>

#include "estimation/angles.hpp"
#include "estimation/objects/dynamic_fence_posts.hpp"

namespace fsae::estimation {
namespace {

constexpr std::int64_t kMs = 1'000'000;

ObjectParams params() {
  ObjectParams p = object_section().defaults();
  p.lidar_forward_m = 0;  // the lidar at the pose's reference point, for hand-worked numbers
  p.min_hits = 1;
  return p;
}

std::vector<FencePost> confirmed(const DynamicFencePosts& d) {
  std::vector<FencePost> out(DynamicFencePosts::kCapacity);
  out.resize(d.confirmed(out));
  return out;
}

TEST(DynamicFencePosts, ObjectAheadAndLeftLandsWhereTheHeadingSaysInTheMap) {
  DynamicFencePosts d(params());
  // Facing east (90 deg): 10 m ahead is +10 east, 2 m to the left is +2 north.
  const ObjectPoint p{10.0F, 2.0F, 7};
  ASSERT_EQ(d.on_objects(0, {100, 200, 90 * kDegToRad}, {&p, 1}), 1U);
  auto posts = confirmed(d);
  ASSERT_EQ(posts.size(), 1U);
  EXPECT_NEAR(posts[0].east_m, 110, 1e-5);
  EXPECT_NEAR(posts[0].north_m, 202, 1e-5);
  EXPECT_EQ(posts[0].object_id, 7);
  // Facing south-west (225 deg): ahead is (-0.707, -0.707), left is (+0.707, -0.707).
  DynamicFencePosts sw(params());
  const ObjectPoint q{4.0F, 1.0F, 1};
  (void)sw.on_objects(0, {0, 0, 225 * kDegToRad}, {&q, 1});
  posts = confirmed(sw);
  ASSERT_EQ(posts.size(), 1U);
  EXPECT_NEAR(posts[0].east_m, -4 * M_SQRT1_2 + 1 * M_SQRT1_2, 1e-5);
  EXPECT_NEAR(posts[0].north_m, -4 * M_SQRT1_2 - 1 * M_SQRT1_2, 1e-5);
}

TEST(DynamicFencePosts, NearbyPointsMergeAndFarOnesAreIgnored) {
  ObjectParams p = params();
  p.min_hits = 2;
  DynamicFencePosts d(p);
  const std::vector<ObjectPoint> pts = {{5, 0, 1}, {5.5F, 0.5F, 1}, {14.9F, 0, 2}, {15.1F, 0, 3}};
  EXPECT_EQ(d.on_objects(0, {0, 0, 0}, pts), 2U) << "one merged post and one at 14.9 m";
  EXPECT_EQ(d.size(), 2U);
  const auto posts = confirmed(d);
  ASSERT_EQ(posts.size(), 1U) << "only the merged post has two sightings";
  EXPECT_NEAR(posts[0].north_m, 5.25, 1e-5);
  EXPECT_NEAR(posts[0].east_m, -0.25, 1e-5);  // left of a north-facing car is west
}

TEST(DynamicFencePosts, PostsAgeOutAfterMaxAgeS) {
  DynamicFencePosts d(params());
  const ObjectPoint p{5, 0, 1};
  (void)d.on_objects(0, {0, 0, 0}, {&p, 1});
  d.age_out(2000 * kMs);
  EXPECT_EQ(d.size(), 1U) << "2.0 s: at the limit";
  d.age_out(2001 * kMs);
  EXPECT_EQ(d.size(), 0U);
}

TEST(DynamicFencePosts, WhenFullTheOldestSightingGivesWay) {
  DynamicFencePosts d(params());
  for (std::size_t i = 0; i < DynamicFencePosts::kCapacity; ++i) {
    // Posts 3 m apart along a line far ahead of successive poses, one per millisecond.
    const ObjectPoint p{1.0F, 0, 1};
    (void)d.on_objects(static_cast<std::int64_t>(i) * kMs, {0, static_cast<double>(i) * 3.0, 0},
                       {&p, 1});
  }
  EXPECT_EQ(d.size(), DynamicFencePosts::kCapacity);
  const ObjectPoint p{1.0F, 0, 9};
  (void)d.on_objects(1000 * kMs, {0, 10'000, 0}, {&p, 1});
  EXPECT_EQ(d.size(), DynamicFencePosts::kCapacity);
  const auto posts = confirmed(d);
  bool first_left = false, newest_in = false;
  for (const FencePost& f : posts) {
    first_left = first_left || std::fabs(f.north_m - 1.0) < 1e-6;
    newest_in = newest_in || f.object_id == 9;
  }
  EXPECT_FALSE(first_left) << "the post seen first and never again was replaced";
  EXPECT_TRUE(newest_in);
}

}  // namespace
}  // namespace fsae::estimation
