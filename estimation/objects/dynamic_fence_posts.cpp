#include "estimation/objects/dynamic_fence_posts.hpp"

#include <cmath>

namespace fsae::estimation {

const config::Section<ObjectParams>& object_section() {
  using P = ObjectParams;
  static const config::Section<P> section{
      "estimation.objects",
      {
          config::real("max_range_m", &P::max_range_m, "m", 0.5, 200.0, 15.0,
                       "Object points farther than this are ignored (original 15)"),
          config::real("dedup_radius_m", &P::dedup_radius_m, "m", 0.05, 20.0, 1.375,
                       "A point this close to a post is that post (original: half of 2.75 m)"),
          config::real("max_age_s", &P::max_age_s, "s", 0.05, 600.0, 2.0,
                       "A post not seen for this long is dropped"),
          config::integer("min_hits", &P::min_hits, "", 1, 1000, 2,
                          "Sightings before a post counts as an obstacle (one scan is noise)"),
      }};
  return section;
}

void DynamicFencePosts::age_out(std::int64_t now_ns) noexcept {
  const auto max_age = static_cast<std::int64_t>(params_.max_age_s * 1e9);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    if (now_ns - posts_[i].last_seen_ns <= max_age) posts_[kept++] = posts_[i];
  }
  count_ = kept;
}

std::size_t DynamicFencePosts::on_objects(std::int64_t now_ns, const Pose2& pose,
                                          std::span<const ObjectPoint> points) noexcept {
  age_out(now_ns);
  // Lidar frame (x forward, y left) to ENU: forward is (sin h, cos h), left is (-cos h, sin h).
  const double s = std::sin(pose.heading_rad), c = std::cos(pose.heading_rad);
  const double r2_max = params_.max_range_m * params_.max_range_m;
  const double dedup2 = params_.dedup_radius_m * params_.dedup_radius_m;
  std::size_t added = 0;
  for (const ObjectPoint& p : points) {
    if (static_cast<double>(p.x_m) * p.x_m + static_cast<double>(p.y_m) * p.y_m > r2_max) continue;
    const double fwd = params_.lidar_forward_m + p.x_m;
    const double left = params_.lidar_left_m + p.y_m;
    const double e = pose.east_m + fwd * s - left * c;
    const double n = pose.north_m + fwd * c + left * s;
    std::size_t best = count_;
    double best_d2 = dedup2;
    for (std::size_t i = 0; i < count_; ++i) {
      const double d2 = (posts_[i].east_m - e) * (posts_[i].east_m - e) +
                        (posts_[i].north_m - n) * (posts_[i].north_m - n);
      if (d2 <= best_d2) best_d2 = d2, best = i;
    }
    if (best < count_) {
      FencePost& post = posts_[best];
      // A running mean of the sightings, so the post settles on the object.
      ++post.hits;
      const double w = 1.0 / post.hits;
      post.east_m += w * (e - post.east_m);
      post.north_m += w * (n - post.north_m);
      post.last_seen_ns = now_ns;
      continue;
    }
    std::size_t slot = count_;
    if (count_ == kCapacity) {  // full: the post seen longest ago gives way
      slot = 0;
      for (std::size_t i = 1; i < count_; ++i) {
        if (posts_[i].last_seen_ns < posts_[slot].last_seen_ns) slot = i;
      }
    } else {
      ++count_;
    }
    posts_[slot] = {e, n, now_ns, now_ns, 1, p.object_id};
    ++added;
  }
  return added;
}

std::size_t DynamicFencePosts::confirmed(std::span<FencePost> out) const noexcept {
  std::size_t n = 0;
  for (std::size_t i = 0; i < count_ && n < out.size(); ++i) {
    if (posts_[i].hits >= static_cast<std::uint32_t>(params_.min_hits)) out[n++] = posts_[i];
  }
  return n;
}

}  // namespace fsae::estimation
