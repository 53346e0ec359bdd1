// The options of the linear-algebra layer: plain data, owned here. The case
// reader fills the case file's [solver] keys with these enums, and the flow
// solvers translate their options (solver/flow_options.hpp) into the structs
// below (nothing in linalg/ reads the case file).
#pragma once

#include <string>

namespace eisph {

// Linear solver for the pressure Poisson equation (linalg/poisson_solver.hpp).
enum class PressureSolver {
  direct,    // sparse LU (Eigen::SparseLU) factorised once, reused every step (default)
  bicgstab,  // BiCGSTAB with an incomplete-LU preconditioner built once (Eigen)
  cg,        // conjugate gradient with a diagonal preconditioner (the paper's; Eigen)
  amg,       // PETSc KSP (GMRES, right-preconditioned) with hypre BoomerAMG
  gamg,      // PETSc KSP (GMRES, right-preconditioned) with PETSc's GAMG
  mumps,     // PETSc's LU through MUMPS, factorised once (the distributed direct solver)
};
constexpr const char* to_string(PressureSolver s) {
  switch (s) {
    case PressureSolver::direct: return "direct";
    case PressureSolver::bicgstab: return "bicgstab";
    case PressureSolver::cg: return "cg";
    case PressureSolver::amg: return "amg";
    case PressureSolver::gamg: return "gamg";
    case PressureSolver::mumps: return "mumps";
  }
  return "?";
}
// The solvers that go through PETSc (linalg/petsc_krylov.hpp).
constexpr bool uses_petsc(PressureSolver s) {
  return s == PressureSolver::amg || s == PressureSolver::gamg || s == PressureSolver::mumps;
}

// Linear solver of the implicit momentum equation (solver/implicit_momentum.hpp).
enum class MomentumSolver {
  bicgstab,  // Eigen's BiCGSTAB with the diagonal preconditioner (default)
  petsc,     // PETSc KSP: BiCGSTAB + Jacobi, preconditioned on the right, unless momentum_petsc_options say otherwise
};
constexpr const char* to_string(MomentumSolver s) { return s == MomentumSolver::petsc ? "petsc" : "bicgstab"; }

// Preconditioner of lisph's BiCGSTAB pressure solve (linalg/krylov_pressure_solver.hpp).
enum class Preconditioner {
  ic,        // incomplete Cholesky of -A_s
  ilut,      // incomplete LU of the pinned A (default: the fastest measured)
  diagonal,  // Jacobi
};

// PoissonSolver (a matrix fixed for the run).
struct PoissonSolverOptions {
  PressureSolver kind = PressureSolver::direct;
  double tolerance = 1e-10;   // iterative solvers: |A q - b| <= tolerance |b|, in (0, 1)
  int max_iterations = 5000;  // iterative solvers, >= 1
  // PETSc solvers: options for PETSc's options database, e.g. "-ksp_type bcgs
  // -pc_hypre_boomeramg_strong_threshold 0.5", each taken with petsc_prefix in
  // front (-pressure_ksp_type ...). They override the defaults of `kind`.
  std::string petsc_options;
  std::string petsc_prefix = "pressure_";
};

// KrylovPressureSolver (lisph: a new matrix every step).
struct KrylovPressureOptions {
  // bicgstab: Eigen's BiCGSTAB with `preconditioner`; amg: PETSc's GMRES with
  // hypre's BoomerAMG (PetscKrylov, its defaults for PressureSolver::amg)
  PressureSolver kind = PressureSolver::bicgstab;
  double tolerance = 1e-8;    // |b - A q| <= tolerance |b|
  int max_iterations = 5000;  // per solve
  Preconditioner preconditioner = Preconditioner::ilut;  // bicgstab only
  std::string petsc_options;                             // amg only: as PoissonSolverOptions'
  std::string petsc_prefix = "pressure_";
};

}  // namespace eisph
