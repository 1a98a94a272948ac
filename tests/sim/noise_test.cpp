// The noise processes against their defining statistics (seeded, many samples, loose bounds).
#include "sim/devices/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fsae::sim {
namespace {

TEST(GaussMarkov, StationarySigmaAndCorrelationTime) {
  Rng rng(7);
  const double sigma = 1.5, tau = 10.0, dt = 0.5;
  GaussMarkov gm(sigma, tau);
  gm.reset(rng);
  std::vector<double> xs;
  for (int i = 0; i < 400000; ++i) xs.push_back(gm.step(rng, dt));
  double s2 = 0;
  for (double x : xs) s2 += x * x;
  const double var = s2 / static_cast<double>(xs.size());
  EXPECT_NEAR(std::sqrt(var), sigma, 0.05 * sigma);
  // Autocorrelation at lag tau is exp(-1) for a first-order process.
  const auto lag = static_cast<std::size_t>(tau / dt);
  double c = 0;
  for (std::size_t i = 0; i + lag < xs.size(); ++i) c += xs[i] * xs[i + lag];
  EXPECT_NEAR(c / static_cast<double>(xs.size() - lag) / var, std::exp(-1.0), 0.05);
}

TEST(GaussMarkov, StepSizeDoesNotChangeTheStatistics) {
  Rng rng(3);
  GaussMarkov gm(2.0, 1.0);
  gm.reset(rng);
  double s2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double v = gm.step(rng, i % 2 == 0 ? 0.01 : 3.0);
    s2 += v * v;
  }
  EXPECT_NEAR(std::sqrt(s2 / n), 2.0, 0.1);
}

TEST(RandomWalk, SpreadGrowsWithSquareRootOfTime) {
  Rng rng(11);
  const double density = 0.2, t = 100.0;
  double s2 = 0;
  const int runs = 2000;
  for (int r = 0; r < runs; ++r) {
    RandomWalk w(density);
    for (int i = 0; i < 100; ++i) w.step(rng, t / 100);
    s2 += w.value() * w.value();
  }
  EXPECT_NEAR(std::sqrt(s2 / runs), density * std::sqrt(t), 0.1 * density * std::sqrt(t));
}

}  // namespace
}  // namespace fsae::sim
