#pragma once
// Internal to control/racing (Eigen is a private dependency): the convex quadratic programme
//   minimise 1/2 x'Hx + g'x  subject to  lo <= x <= up
// by the primal-dual active-set method for box constraints (Hintermueller, Ito and Kunisch,
// SIAM J. Optim. 13(3), 2003): guess which variables sit on which bound, solve the equality-
// constrained system for the rest with a sparse LDLT, re-guess from the multipliers, stop when
// the guess repeats. H must be positive definite. The first guess holds on its bound each
// variable whose bound is exactly 0 (a step from a point on an edge stays there unless the
// multiplier says otherwise).

#include <Eigen/Sparse>

namespace fsae::control::racing::detail {

struct BoxQpResult {
  Eigen::VectorXd x;  // always inside the box (the last guess, clamped, if not converged)
  int iterations = 0;
  bool converged = false;
};

[[nodiscard]] BoxQpResult solve_box_qp(const Eigen::SparseMatrix<double>& h,
                                       const Eigen::VectorXd& g, const Eigen::VectorXd& lo,
                                       const Eigen::VectorXd& up);

}  // namespace fsae::control::racing::detail
