// The lid-driven cube (issue 13's first 3-D geometry): particles on the
// lattice nodes (i, j, k) dx of [0, L]^3, dx = L / N.
//   0 < i, j, k < N       fluid      ((N-1)^3 of them)
//   on a face             boundary   (a wall; the lid is z = L, k = N, moving
//                                     with (U, 0, 0))
//   outside [0, N]^3      dummy      (dummy_layers layers), linked to the
//                                     boundary node it was extruded from,
//                                     (clamp(i), clamp(j), clamp(k)): the
//                                     edges and corners are filled, and their
//                                     dummies link to the edge or corner node.
// A node on two or three faces (an edge or a corner) belongs to one wall, in
// the order x walls, y walls, bottom, lid: its normal and velocity are that
// wall's, so the lid's edges are at rest with the side walls, as the 2-D
// cavity's lid corners are (geometry/cavity.hpp); with
// corners_move_with_lid the lid owns its four edges. Volumes dx^3; ds, the
// wall area a wall particle stands for, dx^2. The cube is described by the
// 2-D cavity's parameters (side, N, lid speed, dummy layers, who owns the
// lid's corners or edges).
#pragma once

#include "geometry/cavity.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

ParticleSet make_lid_driven_cube(const CavityGeometry& geometry);

}  // namespace eisph
