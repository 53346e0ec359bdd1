// A run on several MPI ranks (mpirun -np N build/eisph run CASE.toml).
//
// This is the second stage of eisph's distribution, distributed operators
// on replicated fields. Every rank makes the whole particle set and holds
// every field whole, and steps them in the same order. The particles are
// split into contiguous blocks balanced by their rows' entries, and each rank
// searches the neighbours of its own block and builds only its rows of the
// SPH operators and of the pressure and momentum matrices
// (operators/operator_set.hpp); the pressure unknowns and the momentum
// particles follow the particles' blocks (RowSplit::following). The solves
// go through PETSc on PETSC_COMM_WORLD in that layout
// (linalg/petsc_matrix.hpp), and each solution comes back whole to every
// rank; the step's operator products, the momentum assembly and the
// residuals are computed by blocks of rows and gathered
// (linalg/row_split.hpp, solver/eisph_solver.hpp). So the ranks stay in step,
// every decision the run loop takes
// (steady, blown up, landed on an output time) is the same on all of them,
// and rank 0 alone writes the outputs (fields, checkpoint, profiles, forces,
// summary) and the log. A checkpoint holds the whole state, so it restarts on
// any rank count. What this stage does not distribute: the particles and the
// fields (each rank holds them whole), the boundary rules and the work
// outside the products.
//
// The case's linear solvers are mapped onto their distributed counterparts:
//   solver.pressure_solver   direct -> mumps (PETSc's LU through MUMPS),
//                            bicgstab, cg -> amg (GMRES + BoomerAMG);
//                            amg, gamg, mumps as they are
//   solver.momentum_solver   bicgstab -> petsc (the same BiCGSTAB + Jacobi, in KSP)
// The Lagrangian methods (solver.method = "lisph", "wcsph") stay serial: their
// particles move, and they are refused on several ranks.
#pragma once

#include <string>
#include <vector>

#include "case/case_config.hpp"

namespace eisph {

// Maps `config`'s serial linear solvers onto distributed ones for a run on
// `ranks` > 1 ranks; returns the lines that tell the log what was changed
// (none on one rank). Throws CaseError for a Lagrangian method on several ranks.
std::vector<std::string> distribute_linear_solvers(CaseConfig& config, int ranks);

}  // namespace eisph
