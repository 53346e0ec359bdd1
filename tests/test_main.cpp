// GoogleTest's main with the PETSc session around the tests (PETSc itself
// starts on first use: linalg/petsc_session.hpp).
#include <gtest/gtest.h>

#include "linalg/petsc_session.hpp"

int main(int argc, char** argv) {
  const eisph::PetscSession petsc;
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
