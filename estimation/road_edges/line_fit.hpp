#pragma once
// Incremental least squares of y on x (paper eq. 5): running sums, so a fit grown (or slid) one
// point at a time costs O(1) per point. slope b = s_xy / s_x², intercept ȳ − b x̄, r = s_xy / (s_x
// s_y).

#include <cmath>

namespace fsae::estimation {

class LineFit {
 public:
  void add(double x, double y) noexcept {
    ++n_;
    sx_ += x;
    sy_ += y;
    sxx_ += x * x;
    syy_ += y * y;
    sxy_ += x * y;
  }
  // Takes back a point added earlier: the sums make a sliding window cheap.
  void remove(double x, double y) noexcept {
    --n_;
    sx_ -= x;
    sy_ -= y;
    sxx_ -= x * x;
    syy_ -= y * y;
    sxy_ -= x * y;
  }
  [[nodiscard]] int count() const noexcept { return n_; }
  [[nodiscard]] double slope() const noexcept {
    const double vx = var_x();
    return vx > 0 ? cov() / vx : 0.0;
  }
  [[nodiscard]] double intercept() const noexcept { return mean_y() - slope() * mean_x(); }
  [[nodiscard]] double predict(double x) const noexcept { return intercept() + slope() * x; }
  // The correlation coefficient r, 0 when either variance vanishes.
  [[nodiscard]] double r() const noexcept {
    const double v = var_x() * var_y();
    return v > 0 ? cov() / std::sqrt(v) : 0.0;
  }
  // RMS of the residuals about the fitted line: s_y² (1 − r²).
  [[nodiscard]] double residual_rms() const noexcept {
    const double vx = var_x();
    const double res = vx > 0 ? var_y() - cov() * cov() / vx : var_y();
    return res > 0 ? std::sqrt(res) : 0.0;
  }

 private:
  [[nodiscard]] double mean_x() const noexcept { return n_ ? sx_ / n_ : 0.0; }
  [[nodiscard]] double mean_y() const noexcept { return n_ ? sy_ / n_ : 0.0; }
  [[nodiscard]] double var_x() const noexcept { return n_ ? sxx_ / n_ - mean_x() * mean_x() : 0.0; }
  [[nodiscard]] double var_y() const noexcept { return n_ ? syy_ / n_ - mean_y() * mean_y() : 0.0; }
  [[nodiscard]] double cov() const noexcept { return n_ ? sxy_ / n_ - mean_x() * mean_y() : 0.0; }

  int n_ = 0;
  double sx_ = 0, sy_ = 0, sxx_ = 0, syy_ = 0, sxy_ = 0;
};

}  // namespace fsae::estimation
