#include "app/case_particles.hpp"

#include "geometry/channel.hpp"
#include "geometry/mesh_distribution.hpp"

namespace eisph {

ParticleSet make_case_particles(const CaseConfig& config) {
  return config.mesh.given() ? make_mesh_distribution(config.mesh).particles : make_channel(config.geometry);
}

}  // namespace eisph
