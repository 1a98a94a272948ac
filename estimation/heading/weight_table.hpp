#pragma once
// A piecewise-linear table of the GPS course's weight against speed (paper §3.2, Figure 3):
// the weights come from Elmenreich's inverse-variance method per speed bin, w_G =
// 1 / (1 + σ_G² / σ_I²), linearised between knots. Written in config as text,
// "0.25:0, 1:0.1, 2:0.32", so that a team can paste the knots of its own Figure 3.

#include <array>
#include <cstddef>
#include <string>

namespace fsae::estimation {

class WeightTable {
 public:
  static constexpr std::size_t kMaxKnots = 16;

  // "speed_mps:weight, ..." with speeds strictly increasing from >= 0 and weights in 0..1.
  // Throws std::invalid_argument naming `key` and the bad knot.
  static WeightTable parse(const std::string& text, const std::string& key);

  // Linear between knots, the end weights held beyond them.
  [[nodiscard]] double at(double speed_mps) const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return n_; }

 private:
  std::array<double, kMaxKnots> speed_mps_{};
  std::array<double, kMaxKnots> weight_{};
  std::size_t n_ = 0;
};

}  // namespace fsae::estimation
