#include "control/racing/min_curvature.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <stdexcept>

namespace fsae::control::racing {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Relative weight of sum a_i^2 against the curvature term (whose diagonal is about 6 per point):
// small enough not to move a curved line measurably, large enough to fix straight stretches.
constexpr double kOffsetWeight = 1e-6;
// The active-set guess usually repeats within a handful of solves; this bounds a cycling one.
constexpr int kMaxActiveSetIterations = 200;

enum class Bound : signed char { lower = -1, free = 0, upper = 1 };

// Hessian H and linear term g of 1/2 a'Ha + g'a for the corridor.
void build_quadratic(const Corridor& c, SparseMatrix& h, Eigen::VectorXd& g) {
  const auto& p = c.points;
  const auto n = static_cast<Eigen::Index>(p.size());
  std::vector<Eigen::Triplet<double>> a_entries;
  const Eigen::Index rows = 2 * n;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(rows);
  const auto at = [&](Eigen::Index i) { return static_cast<std::size_t>((i + n) % n); };
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!c.closed && (i == 0 || i == n - 1)) continue;
    const std::size_t im = at(i - 1), i0 = at(i), ip = at(i + 1);
    d(2 * i) = p[im].east_m - 2 * p[i0].east_m + p[ip].east_m;
    d(2 * i + 1) = p[im].north_m - 2 * p[i0].north_m + p[ip].north_m;
    const std::size_t cols[3] = {im, i0, ip};
    const double weights[3] = {1.0, -2.0, 1.0};
    for (int k = 0; k < 3; ++k) {
      const auto col = static_cast<Eigen::Index>(cols[k]);
      a_entries.emplace_back(2 * i, col, weights[k] * p[cols[k]].normal_east);
      a_entries.emplace_back(2 * i + 1, col, weights[k] * p[cols[k]].normal_north);
    }
  }
  SparseMatrix a(rows, n);
  a.setFromTriplets(a_entries.begin(), a_entries.end());
  SparseMatrix eye(n, n);
  eye.setIdentity();
  h = SparseMatrix(a.transpose() * a) + kOffsetWeight * eye;
  g = a.transpose() * d;
}

// Solves H_FF x_F = -(g_F + H_FA x_A) for the free offsets, the rest fixed at their bounds.
void solve_free(const SparseMatrix& h, const Eigen::VectorXd& g, const std::vector<Bound>& state,
                Eigen::VectorXd& x) {
  const auto n = static_cast<Eigen::Index>(state.size());
  std::vector<Eigen::Index> index(state.size(), -1);
  Eigen::Index free_count = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (state[static_cast<std::size_t>(i)] == Bound::free) index[static_cast<std::size_t>(i)] = free_count++;
  }
  if (free_count == 0) return;
  Eigen::VectorXd rhs(free_count);
  std::vector<Eigen::Triplet<double>> entries;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index fi = index[static_cast<std::size_t>(i)];
    if (fi >= 0) rhs(fi) = -g(i);
  }
  for (Eigen::Index col = 0; col < h.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(h, col); it; ++it) {
      const Eigen::Index fr = index[static_cast<std::size_t>(it.row())];
      const Eigen::Index fc = index[static_cast<std::size_t>(it.col())];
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
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(hf);
  if (ldlt.info() != Eigen::Success) {
    throw std::runtime_error("minimum-curvature line: the reduced system is singular");
  }
  const Eigen::VectorXd xf = ldlt.solve(rhs);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index fi = index[static_cast<std::size_t>(i)];
    if (fi >= 0) x(i) = xf(fi);
  }
}

RacingLine line_from_offsets(const Corridor& c, std::vector<double> offset) {
  RacingLine line;
  line.closed = c.closed;
  line.offset_m = std::move(offset);
  const std::size_t n = c.points.size();
  line.east_m.resize(n);
  line.north_m.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = c.points[i];
    line.east_m[i] = q.east_m + line.offset_m[i] * q.normal_east;
    line.north_m[i] = q.north_m + line.offset_m[i] * q.normal_north;
  }
  polyline_curvature(line.east_m, line.north_m, c.closed, line.curvature_1pm, line.segment_m);
  for (const double s : line.segment_m) line.length_m += s;
  return line;
}

}  // namespace

RacingLine minimum_curvature_line(const Corridor& c) {
  const auto n = static_cast<Eigen::Index>(c.points.size());
  if (n < 3) throw std::invalid_argument("minimum-curvature line: fewer than 3 corridor points");
  SparseMatrix h;
  Eigen::VectorXd g;
  build_quadratic(c, h, g);
  Eigen::VectorXd lo(n), up(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    lo(i) = c.points[static_cast<std::size_t>(i)].min_offset_m;
    up(i) = c.points[static_cast<std::size_t>(i)].max_offset_m;
  }
  // The multiplier's scale against an offset: 1 / the mean of H's diagonal.
  const double scale = static_cast<double>(n) / h.diagonal().sum();
  std::vector<Bound> state(static_cast<std::size_t>(n), Bound::free);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(n);
  RacingLine line;
  bool converged = false;
  int iteration = 0;
  for (; iteration < kMaxActiveSetIterations; ++iteration) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto s = state[static_cast<std::size_t>(i)];
      if (s == Bound::lower) x(i) = lo(i);
      if (s == Bound::upper) x(i) = up(i);
    }
    solve_free(h, g, state, x);
    // Multipliers: the gradient an offset held on its edge pushes against it (0 when free).
    const Eigen::VectorXd grad = h * x + g;
    std::vector<Bound> next(state.size());
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      mu(i) = state[k] == Bound::free ? 0.0 : -grad(i);
      const double probe = x(i) + scale * mu(i);
      next[k] = probe > up(i) ? Bound::upper : probe < lo(i) ? Bound::lower : Bound::free;
    }
    if (next == state) {
      converged = true;
      ++iteration;
      break;
    }
    state = std::move(next);
  }
  std::vector<double> offset(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) offset[static_cast<std::size_t>(i)] = std::clamp(x(i), lo(i), up(i));
  line = line_from_offsets(c, std::move(offset));
  line.solver_iterations = iteration;
  line.solver_converged = converged;
  return line;
}

RacingLine centre_line(const Corridor& c) {
  RacingLine line = line_from_offsets(c, std::vector<double>(c.points.size(), 0.0));
  line.solver_converged = true;
  return line;
}

}  // namespace fsae::control::racing
