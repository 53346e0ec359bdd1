#include "app/parallel_run.hpp"

#include <fmt/format.h>

#include "case/case_reader.hpp"

namespace eisph {

std::vector<std::string> distribute_linear_solvers(CaseConfig& config, int ranks) {
  if (ranks <= 1) return {};
  if (config.solver.method != SolverMethod::eisph)
    throw CaseError(fmt::format("{}: solver.method = \"{}\" runs on one MPI rank (its particles move; only the Eulerian "
                                "method is distributed): run it without mpirun, or with mpirun -np 1",
                                config.file.string(), to_string(config.solver.method)));
  std::vector<std::string> notes;
  auto& s = config.solver;
  const PressureSolver pressure = s.pressure_solver;
  if (pressure == PressureSolver::direct) s.pressure_solver = PressureSolver::mumps;
  if (pressure == PressureSolver::bicgstab || pressure == PressureSolver::cg) s.pressure_solver = PressureSolver::amg;
  if (s.pressure_solver != pressure)
    notes.push_back(fmt::format("  {} MPI ranks: pressure solver '{}' -> '{}' (distributed{})", ranks, to_string(pressure),
                                to_string(s.pressure_solver),
                                s.pressure_solver == PressureSolver::mumps ? ", the LU through MUMPS" : ""));
  if (s.momentum == MomentumScheme::semi_implicit && s.momentum_solver == MomentumSolver::bicgstab) {
    s.momentum_solver = MomentumSolver::petsc;
    notes.push_back(fmt::format("  {} MPI ranks: momentum solver 'bicgstab' -> 'petsc' (the same BiCGSTAB + Jacobi, "
                                "distributed)", ranks));
  }
  notes.push_back(fmt::format("  {} MPI ranks: every rank holds every particle and field; the linear solves are "
                              "distributed; rank 0 writes the outputs", ranks));
  return notes;
}

}  // namespace eisph
