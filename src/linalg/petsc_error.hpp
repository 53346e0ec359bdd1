// PETSc error codes as exceptions (for the linalg/petsc_*.cpp files).
#pragma once

#include <petscsys.h>

namespace eisph {

// Throws std::runtime_error("PETSc: <what>: <PETSc's message>") when code != 0.
void petsc_check(PetscErrorCode code, const char* what);

}  // namespace eisph
