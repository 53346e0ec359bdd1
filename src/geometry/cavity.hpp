// The shear-driven cavity (cases.md, section 1), made by make_channel
// (geometry/channel.hpp): particles on the lattice
// nodes (i dx, j dx) of the square [0, L]^2, dx = L/N.
//   0 < i, j < N          fluid      ((N-1)^2 of them)
//   i or j in {0, N}      boundary   (on a wall; the lid is j = N)
//   outside [0, N]^2      dummy      (dummy_layers layers), linked to the
//                                    boundary node it was extruded from:
//                                    (clamp(i, 0, N), clamp(j, 0, N)), so
//                                    corner dummies link to the corner node.
// The lid corners (0, L) and (L, L) are at rest with the side walls unless
// corners_move_with_lid.
#pragma once

#include "geometry/domain_spec.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

struct CavityGeometry {
  double length = 1.0;
  int n = 60;
  double lid_velocity = 1.0;
  int dummy_layers = 4;
  bool corners_move_with_lid = false;
};

// The cavity as a channel (geometry/channel.hpp): lower wall y = 0 and wall
// ends at rest, upper wall y = L moving with the lid; the corners belong to
// the side walls unless corners_move_with_lid.
ChannelGeometry cavity_channel(const CavityGeometry& geometry);

ParticleSet make_cavity(const CavityGeometry& geometry);

}  // namespace eisph
