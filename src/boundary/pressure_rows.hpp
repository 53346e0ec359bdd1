// The pressure Poisson system of fold_pressure_system (boundary_conditions.hpp)
// for a particle distribution that changes every step (lisph), built row by
// row straight into the compressed row-major form that the Krylov solvers and
// PETSc take, without the intermediate products:
//   row k of A = S L P, k the unknown of particle a: L's row a with each
//     column j replaced by P's row j (an unknown: itself, weight 1; a dummy:
//     the unknowns its pressure rule reads, with their weights);
//   row k of A_s = S L S^T: L's row a on the unknowns' columns alone (only
//     when asked: the ic preconditioner's);
//   mean_weights: as fold_pressure_system's.
// The same matrices, their entries summed in another order (so equal to
// round-off); entries that sum to exactly zero are dropped, as there.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "boundary/boundary_conditions.hpp"
#include "operators/sph_operators.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

struct PressureRows {
  SparseMatrix A, A_s;           // A_s: empty unless asked for
  Eigen::VectorXd mean_weights;  // empty when an outlet fixes the pressure level
};
PressureRows fold_pressure_rows(const SparseView& laplacian, const BoundaryConditions& boundary,
                                const ParticleSet& particles, bool with_A_s);

}  // namespace eisph
