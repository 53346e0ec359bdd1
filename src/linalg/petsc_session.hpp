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
// Only one MPI rank is supported so far: petsc_require() throws when the
// process is one of several (mpirun -np N, N > 1).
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
// PetscSession, std::runtime_error if PETSc fails to start or runs on more
// than one rank).
void petsc_require();

}  // namespace eisph
