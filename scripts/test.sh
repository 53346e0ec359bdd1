#!/usr/bin/env bash
# The test suite: builds Release (scripts/setup.sh) and runs every test with
# CTest, then builds with -fsanitize=address,undefined into build-sanitize/
# and runs the tests again there, without the long end-to-end runs (the
# Re = 100 cavities to steady state, the long Lagrangian cavities: 30-60 s
# each under the sanitizers; the Release run covers them, and their code paths
# are in the short cavity tests). gmsh's own leak is suppressed (lsan.supp).
# The sanitizer build is -O1 -g1 (line tables, for the reports' stack traces):
# its compile costs half the CPU of RelWithDebInfo's -O2 -g (poisson_solver.cpp
# 49 s against 91 s), and the build is most of this script's time.
# The tests that start PETSc (and so MPI) run apart, with the leaks openmpi
# leaves at exit suppressed (lsan_petsc.supp); that needs LeakSanitizer's
# slow unwinder, which the other tests are spared. Of the multi-rank tests
# the sanitizers run the 2-rank PETSc tests (22 s); the 3-rank ones and the
# whole-run comparison (MpiRun, 63 s here) run in Release only, which keeps
# CI under 15 minutes (13 min 2 s to 14 min 42 s from a fresh clone, as the
# machine's speed varies). Each test that starts PETSc costs about 6 s here
# under the sanitizers (MPI's start-up and the slow unwinder), so only those
# that do are in that set.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
ctest --test-dir build --output-on-failure -j2

cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DEISPH_SANITIZE=ON -DEISPH_BUILD_BENCH=OFF >/dev/null
cmake --build build-sanitize -j"$(nproc)" --target eisph_tests eisph
# (lisph's default pressure solve is PETSc's amg: its tests, and any test that
# makes a lisph solver, start PETSc; RowSplit: the row split starts PETSc;
# Mpi*: the multi-rank tests, under mpirun)
petsc_tests='^(PetscPressure\.|PetscCavityRun\.|KrylovPressure\.|LagrangianCouette\.Lisph|LagrangianCavity\.Lisph|RunBlowup\.MovingParticles|Mpi|RowSplit\.|OperatorRows\.EachRank|BodyForceEvaluation\.LagrangianSolversRefuseAFieldForce)'
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/scripts/lsan.supp" \
  ctest --test-dir build-sanitize --output-on-failure -j2 -E "^(CavityRe100|LagrangianCavityLong)\.|$petsc_tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/scripts/lsan_petsc.supp":fast_unwind_on_malloc=0 \
  ctest --test-dir build-sanitize --output-on-failure -j2 -R "$petsc_tests" -E '^(MpiRanks3|MpiRun)\.'
