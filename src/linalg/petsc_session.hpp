// PETSc's lifetime in a process. One PetscSession lives in main() (the app's
// and the tests'); PETSc itself is initialised on first use (petsc_require(),
// called by every PETSc object of linalg/), because MPI_Init alone costs
// about 0.5 s here (openmpi's singleton start-up) and most runs and tests use
// no PETSc solver. The session finalises PETSc (and MPI) when it ends, if it
// was initialised.
//
// PETSc is started without its signal handlers (-no_signal_handler: the app
// handles SIGINT and SIGTERM itself) and with its error handler returning the
// error code, which petsc_check (petsc_error.hpp) turns into an exception
// with PETSc's message. Options come from the environment (PETSC_OPTIONS) and
// from each solver's options (linalg/solver_options.hpp), not from argv.
//
// Several MPI ranks (mpirun -np N): the app starts PETSc at once (every rank
// must take part in MPI_Init), and the linear solves through PETSc are
// distributed over PETSC_COMM_WORLD; each rank holds the whole particle set
// and every field, and its own rows of the matrices (linalg/petsc_matrix.hpp:
// each rank fills its own rows, and a solution comes back whole to every rank).
#pragma once

namespace eisph {

class PetscSession {
 public:
  PetscSession();
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;
};

// Initialises PETSc if it is not yet (throws std::logic_error without a live
// PetscSession, std::runtime_error if PETSc fails to start).
void petsc_require();

// The process's rank and the rank count of PETSC_COMM_WORLD (0 and 1 while
// PETSc is not started: a run that uses no PETSc is one process).
int process_rank();
int process_count();

// True on every rank if `flag` is true on any (a collective reduction on
// several ranks; `flag` itself on one): for decisions every rank must take
// together, such as stopping on a signal that reached the ranks at different steps.
bool on_any_process(bool flag);

// Ends every process of the run with `status` (MPI_Abort): for an error met
// by some ranks only (rank 0's output failing, say), which would otherwise
// leave the others waiting in their next collective solve. On one process it
// is std::exit(status).
[[noreturn]] void abort_all_processes(int status);

}  // namespace eisph
