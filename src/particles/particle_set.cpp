#include "particles/particle_set.hpp"

#include <algorithm>

namespace eisph {

std::string_view to_string(ParticleKind kind) {
  switch (kind) {
    case ParticleKind::fluid: return "fluid";
    case ParticleKind::boundary: return "boundary";
    case ParticleKind::dummy: return "dummy";
    case ParticleKind::inlet: return "inlet";
    case ParticleKind::outlet: return "outlet";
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
  prescribed_u.push_back(0.0);
  prescribed_v.push_back(0.0);
  prescribed_p.push_back(0.0);
  normal_x.push_back(0.0);
  normal_y.push_back(0.0);
  ds.push_back(0.0);
  group.push_back(-1);
  return static_cast<int>(x.size() - 1);
}

int ParticleSet::add(double px, double py, double pz, double pvolume, ParticleKind pkind) {
  const int a = add(px, py, pvolume, pkind);
  z.push_back(pz);
  normal_z.push_back(0.0);
  prescribed_w.push_back(0.0);
  return a;
}

int ParticleSet::group_index(const std::string& name) {
  const auto it = std::find(group_names.begin(), group_names.end(), name);
  if (it != group_names.end()) return static_cast<int>(it - group_names.begin());
  group_names.push_back(name);
  return static_cast<int>(group_names.size() - 1);
}

}  // namespace eisph
