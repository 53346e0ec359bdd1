// How big a run will be, before any particle is made: its particle count and
// peak memory, and whether this machine can hold it. The case reader refuses
// a [cavity] or [geometry] case that cannot run (a CaseError naming the key);
// run_case refuses a [mesh] case once the mesh is read, and prints the
// estimate as the run's first line.
//
// The memory model is a fit to measured peaks (run_size.cpp says which); when
// the solver's data structures change, measure again and update
// estimated_peak_bytes.
#pragma once

#include <string>

#include "case/case_config.hpp"

namespace eisph {

// The admissible particle spacing (m). The solver's numbers are powers of
// the spacing, from the volumes (dx^2) to the kernel (1/h^2) and its gradient
// (1/h^3), and its products of them go further: on the 10 x 10 cavity scaled
// (L = 10 dx, U = 1, Re = 100, measured) dx = 1e-76 m ran, 1e-77 m blew up,
// 1e-78 m gave a structurally singular pressure matrix (about where dx^4
// leaves the normal doubles, 2.2e-308); scaled up, dx = 1e79 m ran and 1e84 m
// hung. These bounds keep a wide margin from both.
inline constexpr double min_spacing = 1e-60, max_spacing = 1e60;

// The particle count of a [cavity] or [geometry] case from config.geometry
// (the cavity's once the reader has filled it in; config.mesh not given),
// without making a particle: about area/dx^2 fluid particles, length/dx
// boundary particles along the walls, ends and bodies, dummy_layers times as
// many dummies, and the corners: for the cavity (n + 1 + 2 dummy_layers)^2.
// The walls are sampled at 1025 points, whatever dx. Within a few per cent of
// the particles made for the shipped cases (tests/test_run_size.cpp). A
// double: it may exceed every integer type (inf for a domain whose extent
// overflows).
double estimated_particle_count(const CaseConfig& config);

// The peak resident memory (bytes) of a run of `particles` particles with
// config.solver's method and pressure solver (fitted, see run_size.cpp).
double estimated_peak_bytes(double particles, const CaseConfig& config);

// This machine's memory (bytes): physical memory (sysconf), lowered to the
// cgroup's memory limit if there is one; available: /proc/meminfo
// MemAvailable (at most total).
struct MachineMemory {
  double total = 0, available = 0;
};
MachineMemory machine_memory();

// The largest particle count the solver can index: particle indices are int,
// and each row of an operator matrix (int-indexed entries) holds the particle
// and its neighbours, about 2 x 25 (lattice) to 2 x 31 (meshes) entries.
double max_indexable_particles();

// Why a run of `particles` particles (peak estimate `bytes`) cannot run on
// `machine`; empty if it can. One sentence with the estimate and the limit.
std::string run_size_problem(double particles, double bytes, const MachineMemory& machine);

// Why a particle spacing cannot work (outside [min_spacing, max_spacing]); empty if it can.
std::string spacing_problem(double dx);

// "about 4761 particles, peak memory about 78 MiB (this machine: 23.5 GiB,
// 23 GiB available)" ("4761 particles" when the count is `exact`), and a
// warning when the estimate exceeds what is available.
std::string run_size_text(double particles, double bytes, const MachineMemory& machine, bool exact = false);

}  // namespace eisph
