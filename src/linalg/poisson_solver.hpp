// The pressure Poisson solve A q = b with a matrix fixed for the whole run.
//
// A (the SPH Laplacian with the dummy couplings folded in) is not symmetric:
// a boundary particle's row sees its dummies, whose pressure is its own, but
// no row sees a dummy's coupling back. So the default solvers are for
// general matrices:
//   direct    sparse LU (Eigen::SparseLU, COLAMD ordering), factorised once;
//   bicgstab  BiCGSTAB with an incomplete LU (ILUT) built once;
//   amg, gamg PETSc's GMRES with hypre's BoomerAMG or PETSc's GAMG
//             (linalg/petsc_krylov.hpp), on -A (positive diagonal, as AMG
//             expects), warm-started from the incoming q;
//   mumps     PETSc's LU through MUMPS, factorised once;
//   cg        the paper's conjugate gradient (diagonal preconditioner). CG
//             needs a symmetric matrix, so it solves with the symmetric part
//             A_s (the couplings among fluid and boundary particles, S L S^T,
//             symmetric for equal volumes) and takes the dummy couplings
//             A - A_s from the previous solution (the incoming guess q):
//               A_s q = b - (A - A_s) q_prev,
//             an explicit update of the dummies' pressure, as SPH codes with
//             ghost particles do. Its fixed point is A q = b, so the steady
//             state is the direct solver's; transients differ, and the
//             residual it reports is that of the full A (it includes the lag).
//
// Closed domains (no pressure outlet): A 1 = 0, so p is fixed only up to a
// constant, and b has a part no pressure can balance (the discrete net flux
// through the walls). Both are handled explicitly:
//   1. the left null vector y (A^T y = 0) is computed once; each right-hand
//      side loses its incompatible part, b <- b - (y.b / y.1) 1;
//   2. the constant is fixed by zero mean of q over the "mean weights"
//      (fluid particles, volume-weighted); direct, bicgstab and mumps solve
//      with one row pinned (q_k = 0), exact for a compatible b, then shift
//      the mean. amg and gamg solve the singular system itself, with the
//      constant as PETSc's null space and y as its transpose null space, and
//      then shift the mean: the same q, to the solver tolerance.
// y comes from the LU's transpose solve (direct, mumps: no second
// factorisation, see the constructor), from a PETSc solve of A^T with row k
// pinned (amg, gamg: to 1e-2 of the tolerance, since an error in y is an
// incompatible part left in b), else from a sparse LU of that matrix.
#pragma once

#include <memory>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "linalg/row_split.hpp"
#include "linalg/solver_options.hpp"

namespace eisph {

struct PoissonSolveStats {
  int iterations = 0;       // 0 for the direct solver
  double residual = 0;      // |A q - b| / |b| after the solve (compatible b)
  double incompatible = 0;  // |removed part of b| / |b| (closed domains)
};

class PoissonSolverBackend;

class PoissonSolver {
 public:
  using Matrix = Eigen::SparseMatrix<double>;  // column-major, as Eigen's factorisations want
  // A_s: the symmetric part used by cg (ignored by the others).
  // mean_weights: empty when A is nonsingular (a pressure boundary exists);
  // otherwise the weights of the zero-mean condition (sum to 1).
  // rows: with a PETSc solver, the unknowns each rank owns (default PETSc's
  // split); the Eigen solvers own every row and refuse a distributed split.
  // On several ranks A need hold only this rank's rows; any other
  // rows are dropped.
  PoissonSolver(Matrix A, Matrix A_s, const PoissonSolverOptions& options, Eigen::VectorXd mean_weights,
                const RowSplit& rows = {});
  ~PoissonSolver();
  PoissonSolver(PoissonSolver&&) noexcept;
  PoissonSolver& operator=(PoissonSolver&&) noexcept;

  // q: initial guess in (iterative solvers), solution out.
  PoissonSolveStats solve(Eigen::VectorXd b, Eigen::VectorXd& q);

  // Closed domains: the direction z along which the incompatible part is
  // removed, b <- b - (y.b / y.z) z (default z = 1). Needs y.z != 0.
  void set_compatibility_shift(Eigen::VectorXd z);

  double setup_seconds() const { return setup_seconds_; }
  bool singular() const { return mean_weights_.size() > 0; }

 private:
  Matrix A_;       // during set-up only (freed at its end, or by a PETSc backend once its copy is made)
  Eigen::Index n_ = 0;  // unknowns
  // This rank's block of the unknowns (the given split or PETSc's with a
  // PETSc solver, all of them with Eigen's): each rank checks its share of
  // the residual and one sum gives |A q - b|. With a PETSc solver the
  // product is PETSc's, with its own copy of the solved matrix (and A's
  // pinned row, kept apart on its rank); with Eigen's, residual_rows_ is A.
  RowSplit split_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> residual_rows_;
  Eigen::SparseVector<double> pinned_row_;
  bool petsc_residual_ = false;  // the residual through the backend's PETSc matrix
  Eigen::VectorXd work_;
  Matrix lagged_;  // cg: A - A_s, applied to the previous solution
  Eigen::VectorXd mean_weights_, left_null_, shift_;
  int pinned_ = -1;         // the unknown whose row is pinned (singular A)
  bool row_pinned_ = false;  // the backend solves with that row replaced by q_k = 0
  std::unique_ptr<PoissonSolverBackend> impl_;
  double setup_seconds_ = 0;
};

}  // namespace eisph
