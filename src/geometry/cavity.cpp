#include "geometry/cavity.hpp"

#include "geometry/channel.hpp"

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

ParticleSet make_cavity(const CavityGeometry& g) { return make_channel(cavity_channel(g)); }

}  // namespace eisph
