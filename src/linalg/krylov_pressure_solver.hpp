// The pressure Poisson solve of a matrix that changes every step (lisph:
// the particles move, so A = S L P is rebuilt each step), by a preconditioned
// Krylov method warm-started from the previous step, instead of a new sparse
// LU each step (PoissonSolver's `direct`, which cost 129 of lisph's 149 ms per
// step on the 60 x 60 cavity).
//
// A is not symmetric (a row next to a wall sees the dummies folded onto the
// wall particles they copy, and no row sees the reverse coupling: on a
// disordered 20 x 20 cavity |A - A^T| / |A| = 0.011, tests/
// test_krylov_pressure.cpp), so the Krylov method is BiCGSTAB (Eigen's
// bicgstab()), on A with one row pinned (closed domains, below), stopped when
// |b - A q| <= tolerance |b|. Preconditioners (KrylovPressureOptions):
//   ic        an incomplete Cholesky factor of -A_s (Eigen::IncompleteCholesky,
//             AMD ordering), A_s = S L S^T the couplings among the unknowns
//             without the dummies: symmetric (equal volumes) and, without the
//             dummies' columns, positive definite (its wall rows are strictly
//             diagonally dominant), so the factor exists; it is close to A
//             except in the wall rows. 60 x 60 cavity: ~120 iterations a step.
//   ilut      Eigen's IncompleteLUT of the pinned A (drop tolerance 1e-4, fill 2):
//             ~40 iterations a step; the default (the fastest measured, README);
//   diagonal  Jacobi.
//
// KrylovPressureOptions::kind = amg: the same closed-domain treatment and
// warm starts (below), the solves by PETSc's flexible GMRES (FGMRES: no
// closing preconditioner application; the GMRES iterates) with hypre's BoomerAMG
// (PetscKrylov with PressureSolver::amg's options; solver.petsc_options
// apply) on -M, whose pinned row is +e_k, so that the hierarchy is built
// from a nonsingular matrix with a positive diagonal. The pinned row and two
// solves are used rather than PETSc's null spaces (what PoissonSolver does
// for eisph's fixed matrix) because the transpose null space y of A would
// need a solve with A^T every step. The hierarchy is kept from step to step
// under the same rule as the preconditioners below (with its own budget);
// GMRES gets each step's matrix (PetscKrylov::set_operator).
//
// Closed domains (no outlet): A 1 = 0, and b has a part no pressure can
// balance. The LU path removes it along z = 1 with the left null vector y of
// A (b <- b - (y.b / y.1) 1), solves with row k pinned (q_k = 0), then shifts
// q to zero mean. Computing y needs a solve with A^T, so here the same answer
// comes from two solves with the pinned matrix M (row k of A replaced by e_k)
// and one preconditioner: with ~ meaning "entry k set to 0",
//   q_b = M^-1 b~,   q_1 = M^-1 1~,   q(lambda) = q_b - lambda q_1
// satisfies every row of A q = b - lambda 1 but row k, which is linear in
// lambda: a_k . q(lambda) = b_k - lambda gives
//   lambda = (a_k . q_b - b_k) / (a_k . q_1 - 1)      (= y.b / y.1)
// and q = q(lambda) minus its weighted mean: the LU path's q, to the
// solves' tolerance. Both solves are warm-started: q_1 from the previous
// step's q_1 (the matrix changes little in a step), q_b from the previous
// pressure (q_prev - q_prev[k] + lambda_prev q_1, its value at the previous
// step's answer); the solver object is kept from step to step for them.
//
// The preconditioner is not rebuilt every step: it only has to be close to
// A, which changes little from one step to the next (the unknowns are the
// same particles in the same order). It is rebuilt on the first step, when
// the unknowns change (a particle taken out), and when the iterations since
// the last rebuild beyond the first solve's add up to twice the first
// solve's (at least 20; about what an ILUT build costs: ~70 ms against ~1 ms
// an iteration, 33 iterations after a build on the 60 x 60 cavity), counted
// in iterations so that a run is reproducible to the last bit. The unit
// solve q_1 is needed only to tolerance / (the incompatible fraction of b),
// since it enters q scaled by lambda; the last step's fraction sets it, and
// if the answer's residual is then above twice the tolerance, the solve is
// repeated with q_1 to the full tolerance.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "linalg/solver_options.hpp"
#include "linalg/poisson_solver.hpp"

namespace eisph {

class PetscMatrix;
class PetscKrylov;

class KrylovPressureSolver {
 public:
  using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;  // compressed rows, as PETSc takes them

  // settings: the tolerance, max_iterations and preconditioner of the solves.
  explicit KrylovPressureSolver(const KrylovPressureOptions& settings);
  ~KrylovPressureSolver();
  KrylovPressureSolver(KrylovPressureSolver&&) noexcept;
  KrylovPressureSolver& operator=(KrylovPressureSolver&&) noexcept;

  // This step's matrix. A: the pressure matrix; A_s: its couplings among the
  // unknowns alone (the ic preconditioner's; empty for the others, as
  // fold_pressure_rows gives it when not asked); mean_weights: empty when A is
  // nonsingular (an outlet), else the zero-mean weights (sum 1). The
  // preconditioner is rebuilt when due (see the header's comment), or always
  // with force_rebuild.
  void set_matrix(Matrix A, const Matrix& A_s, Eigen::VectorXd mean_weights, bool force_rebuild = false);

  // q: the previous pressure on the unknowns in (a wrong size: zero), the
  // solution out. iterations in the stats: both solves' sum. Throws
  // std::runtime_error when a solve does not reach the tolerance in
  // max_iterations or gives non-finite values.
  PoissonSolveStats solve(Eigen::VectorXd b, Eigen::VectorXd& q);

  bool singular() const { return mean_weights_.size() > 0; }
  bool amg() const { return settings_.kind == PressureSolver::amg; }
  double setup_seconds() const { return setup_seconds_; }  // the last set_matrix
  std::size_t preconditioner_builds() const { return builds_; }

  class Precond;

 private:
  void build_preconditioner(const Matrix& A_s);
  void set_petsc_operator();  // amg: this step's M for GMRES, the hierarchy kept
  bool solve_pinned(const Eigen::VectorXd& b, Eigen::VectorXd& x, int& iterations, double tolerance) const;

  KrylovPressureOptions settings_;
  Matrix A_, M_;  // A and A with row k pinned (closed domains; else M = A)
  Eigen::VectorXd mean_weights_;
  int pinned_ = -1;
  std::vector<std::pair<Eigen::Index, double>> pinned_row_;  // row k of A: (column, value)
  std::unique_ptr<Precond> pre_;
  // amg: -M with its pinned row +e_k (AMG wants a positive diagonal), made
  // from A row by row (M itself is not formed), the hierarchy's (kept until
  // the next build) and this step's; GMRES + BoomerAMG.
  std::unique_ptr<PetscMatrix> petsc_built_, petsc_matrix_;
  std::unique_ptr<PetscKrylov> petsc_;
  Eigen::VectorXd unit_;  // q_1 of the last solve (closed domains)
  double lambda_ = 0;     // lambda of the last solve
  int iterations_after_build_ = -1;   // the first solve's after the last build
  int excess_iterations_ = 0;         // the iterations beyond the first solve's since the last build
  double last_incompatible_ = 1.0;    // the last solve's incompatible fraction
  std::size_t builds_ = 0;
  double setup_seconds_ = 0;
};

}  // namespace eisph
