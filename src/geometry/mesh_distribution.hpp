// A non-uniform particle distribution from a gmsh triangle mesh ([mesh] of a
// case; the mesh from geometry/gmsh_mesh.hpp).
//
//   fluid      a particle at every interior node of the mesh;
//   boundary   a particle at every node of the boundary edges (kind boundary,
//              inlet or outlet from its [[mesh.boundary]], prescribed u, v, p,
//              group = the physical curve group's name). Where two groups meet,
//              the node's condition is, in this order:
//                a wall over an inlet or outlet (channel.cpp's rule: a corner
//                with an inlet or outlet is a wall particle);
//                of two walls, the slower one (|(u, v)| smaller), so a cavity's
//                lid corners are at rest with the side walls as in [cavity];
//                else the group listed first in [[mesh.boundary]];
//   normal     n_a = perp(x_next - x_prev) / |...|, x_prev and x_next its two
//              neighbours along the boundary, pointing into the fluid (towards
//              the third node of a boundary edge's triangle);
//   ds         ds_a = (|x_a - x_prev| + |x_next - x_a|) / 2, so sum ds = perimeter;
//   spacing    s_a = mean length of the mesh edges at node a; dx = min_a s_a;
//   volume     V_a = sum over a's triangles of area / 3 (the dual area; the
//              solver replaces it by eq. 23, V_a = 1 / sum_b W_ab);
//   dummies    dummy_layers layers at x_a - l s_a n_a (l = 1..layers), linked to
//              a, volume s_a ds_a, spacing s_a. Where the two boundary edges at a
//              turn by more than 30 degrees and the fluid angle is below 180
//              degrees (the cavity's corners, a duct's inlet and outlet corners)
//              the corner is filled with x_a - p s_a n1 - q s_a n2 (p, q = 0..layers,
//              n1, n2 the edges' normals, volume s_a^2 |n1 x n2|); above 180 degrees
//              each edge gets its own column. A dummy in the fluid or within
//              0.5 of its spacing of a particle already placed is dropped
//              (shallower layers first).
//
// Checks (GeometryError "mesh: <file>: ..."): physical curve groups exist;
// every boundary edge is in one; each group has a [[mesh.boundary]] and each
// [[mesh.boundary]] a group; the boundary is a set of closed curves; the local
// spacing of the two ends of a mesh edge differ by at most
// max_spacing_ratio (see there).
//
// Order: fluid, boundary-type (boundary, inlet, outlet), dummies.
#pragma once

#include <vector>

#include "geometry/domain_spec.hpp"
#include "geometry/gmsh_mesh.hpp"
#include "geometry/mesh_domain.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

// The largest ratio r = s_b / s_a of the local spacings at the two ends of a
// mesh edge. The pair's smoothing length is h_ab = 1.2 (s_a + s_b)/2, its
// support 2.5 h_ab = 1.5 (s_a + s_b) = 1.5 (1 + r) s_a, against the finer
// particle's own 3 s_a. Two conditions bound r:
//   the finer particle's pair support may grow to at most 1.5 times its own
//   (h_ab <= 1.5 h_a; its kernel amplitude ~ 1/h_ab^2 then falls to no less
//   than 0.44 of its own): 1.5 (1 + r) <= 4.5, r <= 2;
//   the coarser particle's support must still hold two of its own spacings,
//   so its nearest coarse neighbours are well inside the kernel:
//   1.5 (1 + r)/r >= 2, r <= 3.
// So r <= 2. Well-graded gmsh meshes stay well below: on the shipped cases'
// meshes 99.9 % of the edges have r < 1.4 and the largest is about 1.6 (the
// spacing is a mean over a node's edges, so a sharp size jump of the mesh
// shows as a steep r over an edge or two).
inline constexpr double max_spacing_ratio = 2.0;

struct MeshDistribution {
  ParticleSet particles;         // with spacing filled
  MeshDomain domain;             // the fluid region, for probes and lines
  std::vector<CircleBody> bodies;  // the groups with body = true: centre = centroid of
                                   // their nodes, radius = mean distance to it
};

// From a mesh already read (tests, or read_triangle_mesh).
MeshDistribution make_mesh_distribution(const TriangleMesh& mesh, const MeshGeometry& spec);
// Reads spec.resolved (or spec.file if unresolved) with gmsh, then as above.
MeshDistribution make_mesh_distribution(const MeshGeometry& spec);

}  // namespace eisph
