// The particle set, as a structure of arrays. Particles never move in EISPH.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace eisph {

enum class ParticleKind : int {
  fluid = 0,     // carries the momentum and Poisson equations
  boundary = 1,  // on a wall: holds the wall velocity; pressure from the Poisson equation
  dummy = 2,     // outside a wall: copies (or mirrors) its linked boundary particle
};

std::string_view to_string(ParticleKind kind);

struct ParticleSet {
  std::vector<double> x, y;          // position (m)
  std::vector<double> volume;        // V_a (m^2); mass m_a = rho V_a
  std::vector<ParticleKind> kind;
  std::vector<int> link;             // dummy: index of its boundary particle; else -1
  std::vector<double> wall_u, wall_v;  // boundary: prescribed wall velocity; else 0
  double dx = 0;                     // nominal spacing (m)

  std::size_t size() const { return x.size(); }
  std::size_t count(ParticleKind k) const;
  int add(double px, double py, double pvolume, ParticleKind pkind);
};

}  // namespace eisph
