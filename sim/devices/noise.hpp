#pragma once
// Noise processes for the sensor models. Every model owns a seeded generator, so a scenario's
// seed reproduces a run exactly.

#include <cmath>
#include <cstdint>
#include <random>

namespace fsae::sim {

using Rng = std::mt19937_64;

// White Gaussian noise of a standard deviation (0 gives exactly 0).
inline double gaussian(Rng& rng, double sigma) {
  if (sigma <= 0) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

// First-order Gauss-Markov process: stationary standard deviation sigma, correlation time tau.
// Exact discretisation for any step, so the statistics do not depend on the output rate.
class GaussMarkov {
 public:
  GaussMarkov() = default;
  GaussMarkov(double sigma, double tau_s) : sigma_(sigma), tau_s_(tau_s) {}

  // Starts from the stationary distribution so there is no warm-up transient.
  void reset(Rng& rng) { value_ = gaussian(rng, sigma_); }

  double step(Rng& rng, double dt_s) {
    if (tau_s_ <= 0) return value_ = gaussian(rng, sigma_);
    const double phi = std::exp(-dt_s / tau_s_);
    value_ = phi * value_ + gaussian(rng, sigma_ * std::sqrt(1.0 - phi * phi));
    return value_;
  }
  [[nodiscard]] double value() const { return value_; }

 private:
  double sigma_ = 0;
  double tau_s_ = 0;
  double value_ = 0;
};

// Random walk: the standard deviation grows as density * sqrt(t) (a bias instability).
class RandomWalk {
 public:
  RandomWalk() = default;
  explicit RandomWalk(double density_per_sqrt_s) : density_(density_per_sqrt_s) {}
  double step(Rng& rng, double dt_s) { return value_ += gaussian(rng, density_ * std::sqrt(dt_s)); }
  void set(double v) { value_ = v; }
  [[nodiscard]] double value() const { return value_; }

 private:
  double density_ = 0;
  double value_ = 0;
};

}  // namespace fsae::sim
