#include "geometry/cavity.hpp"

#include <algorithm>
#include <vector>

namespace eisph {

ChannelGeometry cavity_channel(const CavityGeometry& g) {
  ChannelGeometry c;
  const double l = g.length;
  c.dx = l / g.n;
  c.dummy_layers = g.dummy_layers;
  c.x_min = 0;
  c.x_max = l;
  c.lower.shape.points = {{0.0, 0.0}, {l, 0.0}};
  c.upper.shape.points = {{0.0, l}, {l, l}};
  c.upper.u = g.lid_velocity;
  c.ends_own_corners = !g.corners_move_with_lid;
  return c;
}

ParticleSet make_cavity(const CavityGeometry& g) {
  ParticleSet particles;
  const int n = g.n, layers = g.dummy_layers;
  const double dx = g.length / n;
  particles.dx = dx;
  const int side = n + 1 + 2 * layers;
  // Index of lattice node (i, j), -layers <= i, j <= n + layers.
  std::vector<int> index(static_cast<std::size_t>(side * side), -1);
  const auto node = [&](int i, int j) -> int& {
    return index[static_cast<std::size_t>((j + layers) * side + (i + layers))];
  };

  // Fluid and boundary first, so that every dummy's link already exists.
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const bool on_wall = i == 0 || j == 0 || i == n || j == n;
      const int a = particles.add(i * dx, j * dx, dx * dx,
                                  on_wall ? ParticleKind::boundary : ParticleKind::fluid);
      node(i, j) = a;
      const bool corner = i == 0 || i == n;
      if (j == n && (!corner || g.corners_move_with_lid))
        particles.prescribed_u[static_cast<std::size_t>(a)] = g.lid_velocity;
    }
  }
  for (int j = -layers; j <= n + layers; ++j) {
    for (int i = -layers; i <= n + layers; ++i) {
      if (i >= 0 && i <= n && j >= 0 && j <= n) continue;
      const int d = particles.add(i * dx, j * dx, dx * dx, ParticleKind::dummy);
      particles.link[static_cast<std::size_t>(d)] = node(std::clamp(i, 0, n), std::clamp(j, 0, n));
    }
  }
  return particles;
}

}  // namespace eisph
