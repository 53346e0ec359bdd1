// Newton's method on the discrete steady equations of the stabilised
// projection (solver/eisph_solver.hpp). With u = E u_M + g, p = P p_U + p_fixed
// (boundary/boundary_conditions.hpp), the unknowns x = (u_M, v_M, p_U[, c]) solve
//   momentum (fluid, outlet)   -nu L u + div(u u) + 1/rho G p - F = 0
//   continuity (fluid rows)    rho D u - tau Q p - c = 0,   Q = L - D B G
//   wall and inlet rows        -L p - c / t_ref = 0
//   closed domains             sum_a w_a p_a = 0 (zero mean), c the multiplier of the
//                              incompatible part; with an outlet there is no c.
// These are exactly the fixed points of the time step (q = 0, u* = u^n), so
// Newton converges to the state time marching tends to. Each Newton step
// assembles the Jacobian (the convection's derivative changes, the rest is
// fixed) and solves it with a sparse LU.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "boundary/boundary_conditions.hpp"
#include "operators/sph_operators.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

struct SteadyEquations {
  double nu, rho, tau, t_ref, force_x, force_y;
};

class SteadyNewton {
 public:
  SteadyNewton(const ParticleSet& particles, const SparseMatrix& laplacian, const VectorOperator& divergence,
               const VectorOperator& gradient, const BoundaryConditions& boundary, SteadyEquations equations,
               Eigen::VectorXd mean_weights);

  // One Newton step from (u, v, p) on all particles; returns the l2 norm of
  // the residual before the step (scaled: momentum by L/U^2, continuity by L/(rho U)).
  double step(Eigen::VectorXd& u, Eigen::VectorXd& v, Eigen::VectorXd& p);
  double factorisation_seconds() const { return factorisation_seconds_; }
  std::size_t jacobian_nonzeros() const { return jacobian_nonzeros_; }

 private:
  Eigen::VectorXd residual(const Eigen::VectorXd& u, const Eigen::VectorXd& v, const Eigen::VectorXd& p) const;

  const SparseMatrix& L_;
  const VectorOperator& D_;
  const VectorOperator& G_;
  const BoundaryConditions& boundary_;
  SteadyEquations eq_;
  Eigen::VectorXd mean_weights_;
  Eigen::Index m_ = 0, np_ = 0;
  SparseMatrix S_M_, S_fluid_, S_wall_;  // rows of the momentum particles, of fluid and of wall/inlet unknowns
  SparseMatrix Gx_M_, Gy_M_;             // S_M G P / rho
  SparseMatrix Dx_f_, Dy_f_;             // rho S_fluid D E
  SparseMatrix Lp_;                      // S_U (-tau Q on fluid rows, -L on wall rows) P
  SparseMatrix L_E_;                     // S_M (-nu L) E
  Eigen::VectorXd fluid_row_, wall_row_;  // over the pressure unknowns
  double c_ = 0;
  double factorisation_seconds_ = 0;
  std::size_t jacobian_nonzeros_ = 0;
};

}  // namespace eisph
