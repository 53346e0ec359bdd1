cmake_minimum_required(VERSION 3.20)
project(eisph LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EISPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(EISPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EISPH_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(EISPH_BUILD_DIAGNOSTICS "Build validation/diagnostics (eisph_pressure_operators)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(muparser REQUIRED)
# gmsh (Debian: gmsh libgmsh-dev) makes the particles of [mesh] cases: its C++
# API meshes a .geo or reads a .msh (geometry/gmsh_mesh.cpp).
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(FATAL_ERROR "gmsh not found (gmsh.h and libgmsh): install the Debian packages 'gmsh libgmsh-dev' "
                      "(scripts/setup.sh does), or pass -DGMSH_INCLUDE_DIR=... -DGMSH_LIBRARY=...")
endif()

# PETSc (Debian: petsc-dev, built with openmpi, hypre, MUMPS) is the linear
# algebra of the pressure solves `amg`, `gamg` and `mumps` (linalg/petsc_*.hpp).
# Found by pkg-config (PETSc.pc); a PETSc of one's own through PETSC_DIR
# (and PETSC_ARCH) in the environment or on the command line.
find_package(PkgConfig REQUIRED)
if(NOT PETSC_DIR AND DEFINED ENV{PETSC_DIR})
  set(PETSC_DIR "$ENV{PETSC_DIR}")
endif()
if(NOT PETSC_ARCH AND DEFINED ENV{PETSC_ARCH})
  set(PETSC_ARCH "$ENV{PETSC_ARCH}")
endif()
if(PETSC_DIR)
  set(ENV{PKG_CONFIG_PATH} "${PETSC_DIR}/${PETSC_ARCH}/lib/pkgconfig:${PETSC_DIR}/lib/pkgconfig:$ENV{PKG_CONFIG_PATH}")
endif()
pkg_search_module(PETSC IMPORTED_TARGET PETSc petsc)
if(NOT PETSC_FOUND)
  message(FATAL_ERROR "PETSc not found (no PETSc.pc for pkg-config): install the Debian package 'petsc-dev' "
                      "(scripts/setup.sh does), or set PETSC_DIR (and PETSC_ARCH) to a PETSc installation")
endif()
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only: no C++ bindings
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MPI not found: PETSc needs the MPI it was built with (Debian: 'libopenmpi-dev', "
                      "pulled in by 'petsc-dev')")
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# Our objects' symbols stay ours: libgmsh exports its own instantiations of
# Eigen's templates (aligned_malloc, ColPivHouseholderQR, PartialPivLU, ...),
# and an executable that defines the same symbols with default visibility
# interposes them, so that gmsh's calls run our copies, built with another
# Eigen and other flags (an out-of-line ColPivHouseholderQR in a test made
# gmsh's meshing free memory it had not allocated, under AddressSanitizer).
add_compile_options(-fvisibility=hidden -fvisibility-inlines-hidden)
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3 -march=x86-64-v2)
endif()
if(EISPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# One library per layer would be tidier on paper; one core library whose
# sources are grouped by layer (src/<layer>/) keeps the build simple.
file(GLOB_RECURSE EISPH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER EISPH_CORE_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(eisph_core STATIC ${EISPH_CORE_SOURCES})
target_include_directories(eisph_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(eisph_core PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt muparser::muparser ${GMSH_LIBRARY} PkgConfig::PETSC MPI::MPI_CXX)
target_include_directories(eisph_core SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_compile_definitions(eisph_core PUBLIC EISPH_VERSION="${PROJECT_VERSION}"
  EISPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Precompiled headers: Eigen's sparse headers and the standard library are
# parsed once per target instead of once per source file.
target_precompile_headers(eisph_core PRIVATE <Eigen/Core> <Eigen/SparseCore> <filesystem> <string> <vector> <algorithm> <cmath>)

add_executable(eisph src/app/main.cpp)
target_link_libraries(eisph PRIVATE eisph_core)

if(EISPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB EISPH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(eisph_tests ${EISPH_TEST_SOURCES})
  # tests/test_main.cpp: GoogleTest's main with the PETSc session around it.
  target_precompile_headers(eisph_tests PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/SparseCore> <filesystem> <string> <vector> <cmath>)
  target_link_libraries(eisph_tests PRIVATE eisph_core GTest::gtest)
  include(GoogleTest)
  gtest_discover_tests(eisph_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # Multi-rank tests (app/parallel_run.hpp): the PETSc solver tests on 2 and 3
  # ranks (each rank checks the distributed solve against the serial answer it
  # computes itself), and whole runs of build/eisph under mpirun against the
  # one-rank run (tests/mpi_runs_match.py). --oversubscribe: 3 ranks on 2 cores.
  # RUN_SERIAL: ranks that share the cores with other tests spin in their
  # collectives (3 ranks next to another test: 100 s for what takes 3 s alone).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(EISPH_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  foreach(ranks 2 3)
    add_test(NAME MpiRanks${ranks}.PetscSolvers
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks} $<TARGET_FILE:eisph_tests>
                     --gtest_filter=PetscPressure.*:PetscCavityRun.*:RowSplit.*:OperatorRows.*)
    set_tests_properties(MpiRanks${ranks}.PetscSolvers PROPERTIES ENVIRONMENT "${EISPH_MPI_ENV}" TIMEOUT 900 RUN_SERIAL TRUE)
  endforeach()
  add_test(NAME MpiRun.MatchesOneRank
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/mpi_runs_match.py $<TARGET_FILE:eisph>
                   ${MPIEXEC_EXECUTABLE} ${CMAKE_BINARY_DIR}/mpi_runs_match)
  set_tests_properties(MpiRun.MatchesOneRank PROPERTIES ENVIRONMENT "${EISPH_MPI_ENV}" TIMEOUT 900 RUN_SERIAL TRUE)
endif()

if(EISPH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB EISPH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  if(EISPH_BENCH_SOURCES)
    add_executable(eisph_bench ${EISPH_BENCH_SOURCES})
    target_link_libraries(eisph_bench PRIVATE eisph_core benchmark::benchmark)
  endif()
endif()

if(EISPH_BUILD_DIAGNOSTICS)
  add_executable(eisph_pressure_operators validation/diagnostics/pressure_operators.cpp)
  target_link_libraries(eisph_pressure_operators PRIVATE eisph_core)
endif()
