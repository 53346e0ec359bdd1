// The particles of a case: the nodes of its gmsh mesh ([mesh], non-uniform),
// else the lattice of its channel ([geometry] or [cavity]). Every solver
// starts from these; the app makes them once.
#pragma once

#include "case/case_config.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

ParticleSet make_case_particles(const CaseConfig& config);

}  // namespace eisph
