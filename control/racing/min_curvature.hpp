#pragma once
// The minimum-curvature line inside a corridor: offsets a_i along the corridor's normals
// (p_i = c_i + a_i n_i) that minimise the integral of curvature^2 along the line,
// sum_i w_i kappa_i(a)^2 with kappa_i the curvature of the circle through p_{i-1}, p_i, p_{i+1}
// and w_i the line's length around p_i, subject to min_offset_i <= a_i <= max_offset_i. Closed
// lines wrap. A small weight on a_i^2 keeps the problem strictly convex where the centre line
// is straight (any offset turns equally little there) and settles those stretches at the centre.
//
// Gauss-Newton with Levenberg damping: each step linearises kappa in the offsets (a sparse
// Jacobian, three points per row), which makes the step a box-constrained quadratic in the
// offsets, solved by box_qp (primal-dual active set, Eigen's sparse LDLT). The exact curvature
// matters: the plain second difference p_{i-1} - 2 p_i + p_{i+1} is kappa times the spacing
// squared, and since spacing shrinks on the inside of a bend, minimising it pulls the line to
// the inside (on a circular track it picked the inner edge: a 17 m instead of a 23 m radius).
// Pure; allocates (off the loop).

#include <cstddef>
#include <vector>

#include "control/racing/corridor.hpp"

namespace fsae::control::racing {

struct RacingLine {
  bool closed = false;
  std::vector<double> offset_m;  // along each corridor normal, + left
  std::vector<double> east_m;    // the line's points
  std::vector<double> north_m;
  std::vector<double> curvature_1pm;  // signed, + left
  std::vector<double> segment_m;      // point i to i + 1 (closed: the last closes the lap)
  double length_m = 0;
  int solver_iterations = 0;      // Gauss-Newton steps taken
  bool solver_converged = false;  // false: the best line found, still inside the corridor
};

// length_weight_pm3 > 0 adds lambda * sum |p_{i+1} - p_i|^2 (the shortest path's term) to the
// curvature: the family of Braghin et al. ("Race driver model", Computers & Structures 86,
// 2008) between the minimum-curvature line (0) and the shortest path (large). A bend of radius
// R trades the two at about lambda = 1 / R^2.
// start_offset_m: where the solver starts (one per corridor point; e.g. the line of a nearby
// weight); null: the centre line.
[[nodiscard]] RacingLine minimum_curvature_line(
    const Corridor& corridor, double length_weight_pm3 = 0,
    const std::vector<double>* start_offset_m = nullptr);

// The corridor's own centre line in the same form (offsets 0), for comparison.
[[nodiscard]] RacingLine centre_line(const Corridor& corridor);

}  // namespace fsae::control::racing
