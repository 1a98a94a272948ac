#include "control/controllers/lqr_design.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace fsae::control::controllers {
namespace {

// Riccati iteration: P's relative change below this is converged. Each step contracts the error
// by about the square of the slowest closed-loop pole (0.98 at 100 Hz and 1 rad/s), so this is
// reached in a few thousand steps; the cap only stops a model that has no stabilising solution.
constexpr double kRelativeTolerance = 1e-11;
constexpr int kMaxIterations = 200'000;

std::string at_speed(double v_mps) {
  return "control.lqr: at " + std::to_string(v_mps) + " m/s: ";
}

}  // namespace

LqrDiscreteModel lqr_continuous_model(const LqrModel& p, double v) {
  const double m = p.mass_kg, iz = p.yaw_inertia_kgm2;
  const double cf = p.cornering_stiffness_front_npr, cr = p.cornering_stiffness_rear_npr;
  const double lf = p.cg_to_front_m, lr = p.wheelbase_m - p.cg_to_front_m;
  LqrDiscreteModel c;
  c.a.setZero();
  c.b.setZero();
  c.e.setZero();
  // Rajamani eq. 2.45 with 2 C_alpha (per tyre) written as the axle's stiffness.
  c.a(0, 1) = 1.0;
  c.a(1, 1) = -(cf + cr) / (m * v);
  c.a(1, 2) = (cf + cr) / m;
  c.a(1, 3) = (-cf * lf + cr * lr) / (m * v);
  c.a(1, 4) = cf / m;
  c.a(2, 3) = 1.0;
  c.a(3, 1) = -(cf * lf - cr * lr) / (iz * v);
  c.a(3, 2) = (cf * lf - cr * lr) / iz;
  c.a(3, 3) = -(cf * lf * lf + cr * lr * lr) / (iz * v);
  c.a(3, 4) = cf * lf / iz;
  // The servo: the road wheel follows the command with a first-order lag.
  c.a(4, 4) = -1.0 / p.steer_lag_s;
  c.b(4) = 1.0 / p.steer_lag_s;
  c.e(1) = -(cf * lf - cr * lr) / (m * v) - v;
  c.e(3) = -(cf * lf * lf + cr * lr * lr) / (iz * v);
  return c;
}

LqrDiscreteModel lqr_discrete_model(const LqrModel& p, double v, double step_s) {
  const LqrDiscreteModel c = lqr_continuous_model(p, v);
  // Zero-order hold on u and the path's yaw rate: exp([[A, B, E], [0, 0, 0]] dt).
  constexpr int n = int{kLqrStates};
  Eigen::Matrix<double, n + 2, n + 2> big = Eigen::Matrix<double, n + 2, n + 2>::Zero();
  big.topLeftCorner<n, n>() = c.a;
  big.block<n, 1>(0, n) = c.b;
  big.block<n, 1>(0, n + 1) = c.e;
  const Eigen::Matrix<double, n + 2, n + 2> ex = (big * step_s).exp();
  return {ex.topLeftCorner<n, n>(), ex.block<n, 1>(0, n), ex.block<n, 1>(0, n + 1)};
}

LqrDesignResult design_lqr(const LqrDesign& d, LqrConfig& out) {
  LqrDesignResult r;
  out.count = 0;
  out.max_steer_angle_rad = d.max_steer_angle_rad;
  out.rate_limit_per_s = d.rate_limit_per_s;
  out.steer_lag_s = d.model.steer_lag_s;
  const LqrWeights& w = d.weights;
  LqrVector q_diag;
  q_diag << 1.0 / (w.lateral_error_m * w.lateral_error_m),
      1.0 / (w.lateral_rate_mps * w.lateral_rate_mps),
      1.0 / (w.heading_error_rad * w.heading_error_rad),
      1.0 / (w.heading_rate_radps * w.heading_rate_radps), 0.0;
  const LqrMatrix q = q_diag.asDiagonal();
  const double lf = d.model.cg_to_front_m, lr = d.model.wheelbase_m - lf;
  const double m = d.model.mass_kg, big_l = d.model.wheelbase_m;
  const double cf = d.model.cornering_stiffness_front_npr;
  const double cr = d.model.cornering_stiffness_rear_npr;
  // Rajamani §3.2: the understeer gradient (rad per m/s^2 of lateral acceleration).
  const double understeer = m * lr / (cf * big_l) - m * lf / (cr * big_l);
  const auto speeds = static_cast<std::size_t>(
      std::ceil((d.max_speed_mps - d.min_speed_mps) / d.speed_step_mps - 1e-9) + 1.0);
  if (speeds > kLqrMaxSpeeds) {
    r.error = "control.lqr: " + std::to_string(speeds) + " table speeds from " +
              std::to_string(d.min_speed_mps) + " to " + std::to_string(d.max_speed_mps) +
              " m/s exceed the table's " + std::to_string(kLqrMaxSpeeds) +
              "; raise control.lqr.speed_step_mps";
    return r;
  }
  LqrMatrix p = q;  // warm start from the previous speed's solution
  for (std::size_t i = 0; i < speeds; ++i) {
    const double v = d.min_speed_mps + d.speed_step_mps * static_cast<double>(i);
    const LqrDiscreteModel dm = lqr_discrete_model(d.model, v, d.step_s);
    const double steer_rad = std::min(w.steer_rad, big_l * w.steer_lateral_accel_mps2 / (v * v));
    const double rw = 1.0 / (steer_rad * steer_rad);
    Eigen::Matrix<double, 1, int{kLqrStates}> k;
    bool converged = false;
    int it = 0;
    for (; it < kMaxIterations && !converged; ++it) {
      const LqrVector pb = p * dm.b;
      const double s = rw + dm.b.dot(pb);
      k = (pb.transpose() * dm.a) / s;
      const LqrMatrix next = q + dm.a.transpose() * p * (dm.a - dm.b * k);
      const LqrMatrix sym = 0.5 * (next + next.transpose());
      converged = (sym - p).norm() <= kRelativeTolerance * sym.norm();
      p = sym;
    }
    r.max_iterations_used = std::max(r.max_iterations_used, it);
    if (!converged || !p.allFinite() || !k.allFinite()) {
      r.error = at_speed(v) + "the Riccati iteration did not converge in " +
                std::to_string(kMaxIterations) + " steps (check the model's parameters)";
      return r;
    }
    const LqrMatrix closed = dm.a - dm.b * k;
    const double radius = closed.eigenvalues().cwiseAbs().maxCoeff();
    if (!(radius < 1.0)) {
      r.error = at_speed(v) + "the gains do not stabilise the model (spectral radius " +
                std::to_string(radius) + ")";
      return r;
    }
    LqrGainPoint& g = out.table[i];
    g.speed_mps = v;
    for (std::size_t j = 0; j < kLqrStates; ++j) g.k[j] = k(0, static_cast<Eigen::Index>(j));
    g.steer_per_curvature_rad_m = big_l + understeer * v * v;
    g.heading_per_curvature_rad_m = -lr + lf * m * v * v / (cr * big_l);
  }
  out.count = speeds;
  return r;
}

}  // namespace fsae::control::controllers
