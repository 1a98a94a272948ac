// The paper's two-stage filter with real dt: it follows a constant-velocity truth, extrapolates
// between fixes, and restarts after a gap.
#include "estimation/paper_filter/paper_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fsae::estimation {
namespace {

constexpr std::int64_t kMs = 1'000'000;

TEST(PaperFilter, FollowsConstantVelocityAtAnyFixRate) {
  for (const std::int64_t period_ms : {100, 200, 1000}) {
    PaperFilter f(paper_filter_section().defaults());
    std::mt19937_64 rng(11);
    std::normal_distribution<double> pos_noise(0, 1.0), vel_noise(0, 0.1);
    double sum2 = 0;
    int n = 0;
    for (std::int64_t t = 0; t <= 60'000 * kMs; t += period_ms * kMs) {
      const double ts = static_cast<double>(t) * 1e-9;
      f.on_accel(t, 0, 0);
      const PaperFilterOutput o = f.on_gps(t, 3.0 * ts + pos_noise(rng), -2.0 * ts + pos_noise(rng),
                                           3.0 + vel_noise(rng), -2.0 + vel_noise(rng));
      if (ts > 20) {
        sum2 += std::pow(o.east_m - 3.0 * ts, 2) + std::pow(o.north_m + 2.0 * ts, 2);
        ++n;
      }
    }
    const double rms = std::sqrt(sum2 / n);
    EXPECT_LT(rms, 1.3) << period_ms << " ms fixes: RMS " << rms;  // raw GPS: 1.41 m
    // Between fixes: extrapolated with the filtered velocity.
    const PaperFilterOutput mid = f.estimate(60'000 * kMs + period_ms * kMs / 2);
    EXPECT_NEAR(mid.v_east_mps, 3.0, 0.2);
    EXPECT_NEAR(mid.east_m, 3.0 * (60.0 + 0.5e-3 * static_cast<double>(period_ms)), 2.0);
  }
}

TEST(PaperFilter, RestartsAtTheFixAfterAGapLongerThanMaxDt) {
  PaperFilter f(paper_filter_section().defaults());
  EXPECT_FALSE(f.estimate(0).initialised);
  (void)f.on_gps(0, 0, 0, 1, 0);
  (void)f.on_gps(200 * kMs, 0.2, 0, 1, 0);
  const PaperFilterOutput o = f.on_gps(5'000 * kMs, 100, 50, 0, 0);  // 4.8 s later, elsewhere
  EXPECT_DOUBLE_EQ(o.east_m, 100);
  EXPECT_DOUBLE_EQ(o.north_m, 50);
}

}  // namespace
}  // namespace fsae::estimation
