#include "control/racing/box_qp.hpp"

#include <Eigen/SparseCholesky>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace fsae::control::racing::detail {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The guess usually repeats within a handful of solves; this bounds a cycling one.
constexpr int kMaxIterations = 200;

enum class Bound : signed char { lower = -1, free = 0, upper = 1 };

std::size_t at(Eigen::Index i) {
  return static_cast<std::size_t>(i);
}

// Solves H_FF x_F = -(g_F + H_FA x_A) for the free variables, the rest fixed at their bounds.
void solve_free(const SparseMatrix& h, const Eigen::VectorXd& g, const std::vector<Bound>& state,
                Eigen::VectorXd& x) {
  const auto n = static_cast<Eigen::Index>(state.size());
  std::vector<Eigen::Index> index(state.size(), -1);
  Eigen::Index free_count = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[at(i)] == Bound::free) index[at(i)] = free_count++;
  }
  if (free_count == 0) return;
  Eigen::VectorXd rhs(free_count);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (index[at(i)] >= 0) rhs(index[at(i)]) = -g(i);
  }
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index col = 0; col < h.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(h, col); it; ++it) {
      const Eigen::Index fr = index[at(it.row())];
      const Eigen::Index fc = index[at(it.col())];
      if (fr < 0) continue;
      if (fc >= 0) {
        entries.emplace_back(fr, fc, it.value());
      } else {
        rhs(fr) -= it.value() * x(it.col());
      }
    }
  }
  SparseMatrix hf(free_count, free_count);
  hf.setFromTriplets(entries.begin(), entries.end());
  // Natural order: H is banded (three-point curvature, two-point length) with a closed lap's
  // wrap in the corners, so the fill is a thin border; AMD's reordering cost more than the
  // factorisation (perf, 2026-12-21: 31 % of a bound's time).
  const Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt(hf);
  if (ldlt.info() != Eigen::Success) {
    throw std::runtime_error("box QP: the reduced system is not positive definite");
  }
  const Eigen::VectorXd xf = ldlt.solve(rhs);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (index[at(i)] >= 0) x(i) = xf(index[at(i)]);
  }
}

}  // namespace

BoxQpResult solve_box_qp(const SparseMatrix& h, const Eigen::VectorXd& g, const Eigen::VectorXd& lo,
                         const Eigen::VectorXd& up) {
  const Eigen::Index n = g.size();
  // The multiplier's scale against a variable: 1 / the mean of H's diagonal.
  const double scale = static_cast<double>(n) / h.diagonal().sum();
  // The first guess holds on its bound every variable whose bound is 0 (a step from a point
  // already on an edge): the step problems of a Gauss-Newton solve start next to their answer
  // then (measured 2026-12-21 on the autocross: 32-59 iterations from all-free, some cycling
  // to the limit; 1-3 from this guess).
  std::vector<Bound> state(at(n), Bound::free);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (lo(i) == 0.0) state[at(i)] = Bound::lower;
    if (up(i) == 0.0) state[at(i)] = Bound::upper;
  }
  BoxQpResult r;
  r.x = Eigen::VectorXd::Zero(n);
  for (; r.iterations < kMaxIterations && !r.converged; ++r.iterations) {
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[at(i)] == Bound::lower) r.x(i) = lo(i);
      if (state[at(i)] == Bound::upper) r.x(i) = up(i);
    }
    solve_free(h, g, state, r.x);
    // A bound variable's multiplier is the gradient pushing it against its bound.
    const Eigen::VectorXd grad = h * r.x + g;
    std::vector<Bound> next(state.size());
    for (Eigen::Index i = 0; i < n; ++i) {
      const double mu = state[at(i)] == Bound::free ? 0.0 : -grad(i);
      const double probe = r.x(i) + scale * mu;
      next[at(i)] = probe > up(i) ? Bound::upper : probe < lo(i) ? Bound::lower : Bound::free;
    }
    r.converged = next == state;
    state = std::move(next);
  }
  r.x = r.x.cwiseMax(lo).cwiseMin(up);
  return r;
}

}  // namespace fsae::control::racing::detail
