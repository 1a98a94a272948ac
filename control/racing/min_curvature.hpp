#pragma once
// The minimum-curvature line inside a corridor: offsets a_i along the corridor's normals that
// minimise sum_i |p_{i-1} - 2 p_i + p_{i+1}|^2 with p_i = c_i + a_i n_i (the second difference
// of evenly spaced points is curvature * spacing^2, so this is a quadratic in the offsets),
// subject to min_offset_i <= a_i <= max_offset_i. Closed lines wrap. A small weight on a_i^2
// keeps the problem strictly convex where the centre line is straight (there any offset turns
// equally little) and settles those stretches at the centre.
//
// Solved by the primal-dual active-set method for box constraints (Hintermueller, Ito and
// Kunisch, SIAM J. Optim. 13(3), 2003): guess which offsets sit on which edge, solve the
// equality-constrained system for the rest with Eigen's sparse LDLT, re-guess from the
// multipliers, stop when the guess repeats. Pure; allocates (off the loop).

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
  int solver_iterations = 0;
  bool solver_converged = false;  // false: the last guess, clamped inside the corridor
};

[[nodiscard]] RacingLine minimum_curvature_line(const Corridor& corridor);

// The corridor's own centre line in the same form (offsets 0), for comparison.
[[nodiscard]] RacingLine centre_line(const Corridor& corridor);

}  // namespace fsae::control::racing
