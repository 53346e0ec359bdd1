#include "linalg/petsc_session.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "linalg/petsc_error.hpp"

namespace eisph {

namespace {
int live_sessions = 0;
bool started_here = false;  // PetscInitialize was called by petsc_require()
}  // namespace

void petsc_check(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw std::runtime_error(std::string("PETSc: ") + what + ": " + (text != nullptr ? text : "error") + " (code " +
                           std::to_string(static_cast<int>(code)) + ")");
}

PetscSession::PetscSession() { ++live_sessions; }

PetscSession::~PetscSession() {
  if (--live_sessions > 0 || !started_here) return;
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (!finalized && PetscFinalize() != 0) std::fprintf(stderr, "eisph: warning: PetscFinalize failed\n");
  started_here = false;
}

void petsc_require() {
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (initialized) return;
  if (live_sessions == 0) throw std::logic_error("PETSc used without a PetscSession in main()");
  PetscBool finalized = PETSC_FALSE;
  PetscFinalized(&finalized);
  if (finalized) throw std::logic_error("PETSc used after it was finalised");
  static char program[] = "eisph";
  static char no_signal_handler[] = "-no_signal_handler";
  static char* args[] = {program, no_signal_handler, nullptr};
  int argc = 2;
  char** argv = args;
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0)
    throw std::runtime_error("PETSc: PetscInitialize failed");
  started_here = true;
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
}

namespace {
bool petsc_running() {
  PetscBool initialized = PETSC_FALSE, finalized = PETSC_FALSE;
  PetscInitialized(&initialized);
  PetscFinalized(&finalized);
  return initialized && !finalized;
}
}  // namespace

int process_rank() {
  if (!petsc_running()) return 0;
  PetscMPIInt rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  return rank;
}

int process_count() {
  if (!petsc_running()) return 1;
  PetscMPIInt size = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  return size;
}

void abort_all_processes(int status) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (process_count() > 1) MPI_Abort(PETSC_COMM_WORLD, status);
  std::exit(status);
}

bool on_any_process(bool flag) {
  if (process_count() == 1) return flag;
  int local = flag ? 1 : 0, any = 0;
  if (MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Allreduce failed");
  return any != 0;
}

}  // namespace eisph
