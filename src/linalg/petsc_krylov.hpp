// A PETSc linear solver (KSP and its preconditioner) for one matrix, kept
// for the run: the preconditioner (AMG hierarchy or LU factors) is built by
// the constructor and reused by every solve, until the matrix's values
// change (PetscMatrix::Refill): the next solve then rebuilds it.
//
// Two users: the pressure (a fixed matrix; PoissonSolverOptions below) and
// the implicit momentum (new values each step; PetscSolverSettings, with its
// own defaults and prefix, solver/implicit_momentum.hpp).
//
// What the pressure solves is chosen by PoissonSolverOptions::kind, as PETSc options
// under the solver's prefix (default -pressure_), which the options'
// petsc_options string overrides, and PETSC_OPTIONS in the environment
// (full names: -pressure_ksp_monitor) overrides both. A caller's option that
// the set-up does not read (misspelt, or not an option of this solver) is an
// error (std::invalid_argument), not silently ignored.
// The defaults:
//   amg    -ksp_type fgmres -pc_type hypre -pc_hypre_type boomeramg
//          -pc_hypre_boomeramg_relax_type_down l1-Gauss-Seidel
//          -pc_hypre_boomeramg_relax_type_up backward-l1-Gauss-Seidel
//   gamg   -ksp_type fgmres -pc_type gamg -pc_gamg_sym_graph true
//   mumps  -ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps
// GMRES because the matrices are not symmetric, flexible GMRES because it
// is preconditioned on the right, so that the test |b - A x| <= tolerance |b|
// (PETSc's default test with rtol = tolerance, atol = 0) is on the true
// residual, without the extra preconditioner application with which plain
// right-preconditioned GMRES forms its solution. The iterative solves start
// from the x passed in (a warm start; a zero x is passed to KSP as a zero
// guess, whose first residual needs no product).
//
// The options are in PETSc's global database only while the solver is set
// up (the .cpp's ScopedOptions), so that solvers made one after the other
// with the same prefix do not inherit each other's options. Options PETSc
// reads at every solve (-ksp_view, -ksp_converged_reason) therefore work from
// PETSC_OPTIONS only; -ksp_monitor works from both.
//
// Singular matrices (PetscNullSpace::constant): the constant vector is the null
// space (MatSetNullSpace) and, if given, the left null vector y the
// transpose null space (MatSetTransposeNullSpace: KSP projects b onto
// y^perp before it iterates); the coarsest AMG level is relaxed instead of
// solved exactly (see singular_options in the .cpp). For LU (mumps) the
// caller pins a row instead.
#pragma once

#include <string>

#include <Eigen/Core>
#include <petscksp.h>

#include "linalg/petsc_matrix.hpp"
#include "linalg/solver_options.hpp"

namespace eisph {

// A solver described by PETSc options alone.
struct PetscSolverSettings {
  std::string name;          // for messages: "pressure", "momentum"
  std::string defaults;      // its own options, e.g. "-ksp_type bcgs -pc_type jacobi"
  std::string options;       // the caller's, which override the defaults (each must be used)
  std::string prefix;        // "-<prefix>ksp_type ...", e.g. "momentum_"
  double tolerance = 1e-10;  // |b - A x| <= tolerance |b| (with the preconditioner on the right)
  int max_iterations = 5000;
};

// The null spaces of a singular matrix.
struct PetscNullSpace {
  bool constant = false;  // A 1 = 0
  Eigen::VectorXd left;   // y with A^T y = 0, or empty
};

class PetscKrylov {
 public:
  // A: kept by reference (it must outlive the solver). kind: amg, gamg or mumps.
  PetscKrylov(const PetscMatrix& A, const PoissonSolverOptions& options, const PetscNullSpace& null_space = {});
  PetscKrylov(const PetscMatrix& A, const PetscSolverSettings& settings, const PetscNullSpace& null_space = {});
  ~PetscKrylov();
  PetscKrylov(const PetscKrylov&) = delete;
  PetscKrylov& operator=(const PetscKrylov&) = delete;

  // x: the initial guess in (iterative solvers), the solution out. Returns
  // the iterations (0 for preonly, as for a direct solver). Throws std::runtime_error when KSP
  // diverges or stops at max_iterations.
  int solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  // |b - A x| of the last solve as KSP computed it (with the preconditioner on
  // the right, the unpreconditioned residual; 0 after a direct solve's preonly).
  double residual_norm() const;
  // A new operator of the same size for the next solves, the preconditioner
  // kept as built from the constructor's matrix (KSPSetReusePreconditioner;
  // hypre keeps its own copy of the hierarchy). A: kept by reference, as the
  // constructor's, which must stay alive too (the preconditioning matrix).
  void set_operator(const PetscMatrix& A);
  // The relative tolerance of the next solves (the constructor's: options.tolerance).
  void set_tolerance(double tolerance);
  // A^T x = b, from a zero guess (LU: the factors' transpose solve).
  int solve_transpose(const Eigen::VectorXd& b, Eigen::VectorXd& x);

  bool direct() const { return direct_; }  // preonly: one application of the preconditioner
  std::string describe() const;            // "gmres + hypre", "preonly + lu (mumps)"

 private:
  void set_up(const PetscSolverSettings& settings, const PetscNullSpace& null_space);
  void release();
  void set_null_spaces(const Eigen::VectorXd& left_null);
  int finish(const char* what);

  const PetscMatrix& A_;
  KSP ksp_ = nullptr;
  MatNullSpace null_space_ = nullptr, transpose_null_space_ = nullptr;
  PetscVector b_, x_;
  PetscVector y_;  // the left null vector, normalised
  bool direct_ = false;
  std::string name_;  // PetscSolverSettings::name
  double tolerance_ = 0;
  int max_iterations_ = 0;
};

}  // namespace eisph
