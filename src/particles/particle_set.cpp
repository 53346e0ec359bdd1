#include "particles/particle_set.hpp"

#include <algorithm>

namespace eisph {

std::string_view to_string(ParticleKind kind) {
  switch (kind) {
    case ParticleKind::fluid: return "fluid";
    case ParticleKind::boundary: return "boundary";
    case ParticleKind::dummy: return "dummy";
  }
  return "unknown";
}

std::size_t ParticleSet::count(ParticleKind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

int ParticleSet::add(double px, double py, double pvolume, ParticleKind pkind) {
  x.push_back(px);
  y.push_back(py);
  volume.push_back(pvolume);
  kind.push_back(pkind);
  link.push_back(-1);
  wall_u.push_back(0.0);
  wall_v.push_back(0.0);
  return static_cast<int>(x.size() - 1);
}

}  // namespace eisph
