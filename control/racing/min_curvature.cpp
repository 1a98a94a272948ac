#include "control/racing/min_curvature.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "control/racing/box_qp.hpp"

namespace fsae::control::racing {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Weight of sum a_i^2 against the curvature term: far below the terms a bend contributes
// (kappa ~ 0.1 /m, derivatives ~ 2 /m^2 per metre of offset), enough to fix a straight.
constexpr double kOffsetWeight = 1e-8;
// Finite-difference step for the Jacobian (m): curvature is smooth at this scale.
constexpr double kJacobianStepM = 1e-5;
// Stop when no offset moves more than this (m) in an accepted step.
constexpr double kStepTolM = 1e-6;
constexpr int kMaxSteps = 100;
// Levenberg damping starts and stays tiny unless a step fails: the lap's uniform mode (all
// offsets out together) has a Hessian of order n / R^4, which any larger damping would swamp.
constexpr double kInitialDamping = 1e-12;

std::size_t at(Eigen::Index i) {
  return static_cast<std::size_t>(i);
}

// Everything the curvature of the line with offsets x needs, evaluated point by point.
struct LineModel {
  const Corridor& c;
  Eigen::Index n;
  double length_weight;  // on sum |p_{i+1} - p_i|^2, per m^3
  [[nodiscard]] Eigen::Index segments() const { return c.closed ? n : n - 1; }

  [[nodiscard]] bool counted(Eigen::Index i) const { return c.closed || (i > 0 && i < n - 1); }
  [[nodiscard]] Eigen::Index wrap(Eigen::Index i) const { return (i + n) % n; }
  [[nodiscard]] double east(const Eigen::VectorXd& x, Eigen::Index i) const {
    return c.points[at(i)].east_m + x(i) * c.points[at(i)].normal_east;
  }
  [[nodiscard]] double north(const Eigen::VectorXd& x, Eigen::Index i) const {
    return c.points[at(i)].north_m + x(i) * c.points[at(i)].normal_north;
  }
  [[nodiscard]] double kappa(const Eigen::VectorXd& x, Eigen::Index i) const {
    const Eigen::Index a = wrap(i - 1), b = wrap(i + 1);
    return menger_curvature_1pm(east(x, a), north(x, a), east(x, i), north(x, i), east(x, b),
                                north(x, b));
  }
  // The line's length around point i: half of each segment touching it.
  [[nodiscard]] double weight(const Eigen::VectorXd& x, Eigen::Index i) const {
    const Eigen::Index a = wrap(i - 1), b = wrap(i + 1);
    return 0.5 * (std::hypot(east(x, i) - east(x, a), north(x, i) - north(x, a)) +
                  std::hypot(east(x, b) - east(x, i), north(x, b) - north(x, i)));
  }
  [[nodiscard]] double objective(const Eigen::VectorXd& x) const {
    double sum = kOffsetWeight * x.squaredNorm();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (counted(i)) sum += weight(x, i) * kappa(x, i) * kappa(x, i);
    }
    for (Eigen::Index i = 0; i < segments(); ++i) {
      const Eigen::Index j = wrap(i + 1);
      const double dx = east(x, j) - east(x, i), dy = north(x, j) - north(x, i);
      sum += length_weight * (dx * dx + dy * dy);
    }
    return sum;
  }
};

// The Gauss-Newton quadratic of a step d from x: 1/2 d'Hd + g'd with the curvature
// linearised, the weights held at x, and damping on |d|^2.
void step_quadratic(const LineModel& m, const Eigen::VectorXd& x, double damping, SparseMatrix& h,
                    Eigen::VectorXd& g) {
  const Eigen::Index n = m.n;
  std::vector<Eigen::Triplet<double>> jac;
  Eigen::VectorXd r = Eigen::VectorXd::Zero(n);  // sqrt(w_i) kappa_i
  Eigen::VectorXd sw = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!m.counted(i)) continue;
    sw(i) = std::sqrt(m.weight(x, i));
    r(i) = sw(i) * m.kappa(x, i);
  }
  Eigen::VectorXd probe = x;
  for (Eigen::Index j = 0; j < n; ++j) {
    for (const Eigen::Index i : {m.wrap(j - 1), j, m.wrap(j + 1)}) {
      if (!m.counted(i)) continue;
      probe(j) = x(j) + kJacobianStepM;
      const double up = m.kappa(probe, i);
      probe(j) = x(j) - kJacobianStepM;
      const double down = m.kappa(probe, i);
      probe(j) = x(j);
      jac.emplace_back(i, j, sw(i) * (up - down) / (2 * kJacobianStepM));
    }
  }
  // The length term's residuals sqrt(lambda) (p_{i+1} - p_i) are linear in the offsets: exact.
  const Eigen::Index rows = n + 2 * m.segments();
  Eigen::VectorXd res = Eigen::VectorXd::Zero(rows);
  res.head(n) = r;
  const double sl = std::sqrt(m.length_weight);
  if (sl > 0) {
    for (Eigen::Index i = 0; i < m.segments(); ++i) {
      const Eigen::Index j = m.wrap(i + 1);
      const auto& pi = m.c.points[at(i)];
      const auto& pj = m.c.points[at(j)];
      res(n + 2 * i) = sl * (m.east(x, j) - m.east(x, i));
      res(n + 2 * i + 1) = sl * (m.north(x, j) - m.north(x, i));
      jac.emplace_back(n + 2 * i, i, -sl * pi.normal_east);
      jac.emplace_back(n + 2 * i, j, sl * pj.normal_east);
      jac.emplace_back(n + 2 * i + 1, i, -sl * pi.normal_north);
      jac.emplace_back(n + 2 * i + 1, j, sl * pj.normal_north);
    }
  }
  SparseMatrix jm(rows, n);
  jm.setFromTriplets(jac.begin(), jac.end());
  SparseMatrix eye(n, n);
  eye.setIdentity();
  h = 2.0 * (SparseMatrix(jm.transpose() * jm) + (kOffsetWeight + damping) * eye);
  g = 2.0 * (jm.transpose() * res + kOffsetWeight * x);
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

RacingLine minimum_curvature_line(const Corridor& c, double length_weight_pm3,
                                  const std::vector<double>* start_offset_m) {
  const auto n = static_cast<Eigen::Index>(c.points.size());
  if (n < 3) throw std::invalid_argument("minimum-curvature line: fewer than 3 corridor points");
  if (!(length_weight_pm3 >= 0) || !std::isfinite(length_weight_pm3)) {
    throw std::invalid_argument("minimum-curvature line: the length weight must be >= 0");
  }
  const LineModel model{c, n, length_weight_pm3};
  Eigen::VectorXd lo(n), up(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    lo(i) = c.points[at(i)].min_offset_m;
    up(i) = c.points[at(i)].max_offset_m;
  }
  if (start_offset_m != nullptr && start_offset_m->size() != c.points.size()) {
    throw std::invalid_argument("minimum-curvature line: start offsets do not match the corridor");
  }
  // From the start given or the centre line, moved inside the corridor.
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  if (start_offset_m != nullptr) {
    for (Eigen::Index i = 0; i < n; ++i) x(i) = (*start_offset_m)[at(i)];
  }
  x = x.cwiseMax(lo).cwiseMin(up);
  double cost = model.objective(x);
  double damping = kInitialDamping;
  bool converged = false;
  int steps = 0;
  SparseMatrix h;
  Eigen::VectorXd g;
  while (steps < kMaxSteps && !converged) {
    step_quadratic(model, x, damping, h, g);
    const detail::BoxQpResult qp = detail::solve_box_qp(h, g, lo - x, up - x);
    const Eigen::VectorXd next = (x + qp.x).cwiseMax(lo).cwiseMin(up);
    const double next_cost = model.objective(next);
    if (next_cost <= cost) {
      converged = qp.converged && (next - x).lpNorm<Eigen::Infinity>() < kStepTolM;
      x = next;
      cost = next_cost;
      damping = std::max(damping / 4, kInitialDamping);
      ++steps;
    } else if (damping > 1e6) {
      converged = true;  // no step downhill at any damping: a minimum to the solver's accuracy
    } else {
      damping *= 10;
    }
  }
  std::vector<double> offset(at(n));
  for (Eigen::Index i = 0; i < n; ++i) offset[at(i)] = x(i);
  RacingLine line = line_from_offsets(c, std::move(offset));
  line.solver_iterations = steps;
  line.solver_converged = converged;
  return line;
}

RacingLine centre_line(const Corridor& c) {
  RacingLine line = line_from_offsets(c, std::vector<double>(c.points.size(), 0.0));
  line.solver_converged = true;
  return line;
}

}  // namespace fsae::control::racing
