// The lid-driven cube's particles (geometry/box.hpp): the counts of each
// kind, the walls' normals and velocities (who owns an edge), the dummies'
// links, and that every particle with equations has the whole lattice
// stencil in its support (no holes in the dummy layers, edges and corners
// filled).
#include "geometry/box.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "neighbours/neighbour_pairs.hpp"

namespace eisph {
namespace {

long cube(long m) { return m * m * m; }

TEST(LidDrivenCube, CountsOfEachKind) {
  for (const int n : {4, 9}) {
    CavityGeometry g;
    g.n = n;
    const ParticleSet p = make_lid_driven_cube(g);
    ASSERT_EQ(p.dimension(), 3);
    EXPECT_EQ(static_cast<long>(p.count(ParticleKind::fluid)), cube(n - 1));
    EXPECT_EQ(static_cast<long>(p.count(ParticleKind::boundary)), cube(n + 1) - cube(n - 1));
    EXPECT_EQ(static_cast<long>(p.count(ParticleKind::dummy)), cube(n + 1 + 2 * g.dummy_layers) - cube(n + 1));
    EXPECT_EQ(p.z.size(), p.size());
    EXPECT_EQ(p.normal_z.size(), p.size());
    EXPECT_EQ(p.prescribed_w.size(), p.size());
    EXPECT_DOUBLE_EQ(p.volume.front(), p.dx * p.dx * p.dx);
  }
}

TEST(LidDrivenCube, WallsOwnTheirNodesAndTheLidsEdgesAreAtRest) {
  CavityGeometry g;
  g.n = 6;
  g.lid_velocity = 2.0;
  for (const bool edges_move : {false, true}) {
    g.corners_move_with_lid = edges_move;
    const ParticleSet p = make_lid_driven_cube(g);
    const double L = g.length, tol = 1e-12;
    std::size_t moving = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
      if (p.kind[a] != ParticleKind::boundary) continue;
      // A unit normal along one axis, into the cube: a step along it stays inside.
      const double nx = p.normal_x[a], ny = p.normal_y[a], nz = p.normal_z[a];
      EXPECT_DOUBLE_EQ(std::abs(nx) + std::abs(ny) + std::abs(nz), 1.0) << "a = " << a;
      const double x = p.x[a] + nx * p.dx, y = p.y[a] + ny * p.dx, z = p.z[a] + nz * p.dx;
      EXPECT_TRUE(x > -tol && x < L + tol && y > -tol && y < L + tol && z > -tol && z < L + tol) << "a = " << a;
      EXPECT_DOUBLE_EQ(p.ds[a], p.dx * p.dx);
      if (p.prescribed_u[a] != 0.0) {
        ++moving;
        EXPECT_EQ(p.prescribed_u[a], 2.0);
        EXPECT_NEAR(p.z[a], L, tol);  // only the lid moves
        EXPECT_EQ(nz, -1.0);
        EXPECT_EQ(p.group_names[static_cast<std::size_t>(p.group[a])], "lid");
      }
      EXPECT_EQ(p.prescribed_v[a], 0.0);
      EXPECT_EQ(p.prescribed_w[a], 0.0);
    }
    // The lid face has (n+1)^2 nodes; its (n-1)^2 inner ones move, and its edges
    // too when the lid owns them.
    EXPECT_EQ(moving, static_cast<std::size_t>(edges_move ? (g.n + 1) * (g.n + 1) : (g.n - 1) * (g.n - 1)));
  }
}

TEST(LidDrivenCube, DummiesLinkToTheWallNodeTheyWereExtrudedFrom) {
  CavityGeometry g;
  g.n = 5;
  const ParticleSet p = make_lid_driven_cube(g);
  const double L = g.length;
  for (std::size_t d = 0; d < p.size(); ++d) {
    if (p.kind[d] != ParticleKind::dummy) continue;
    ASSERT_GE(p.link[d], 0);
    const auto b = static_cast<std::size_t>(p.link[d]);
    EXPECT_EQ(p.kind[b], ParticleKind::boundary);
    // The link is the nearest point of the cube: each coordinate clamped to [0, L].
    EXPECT_NEAR(p.x[b], std::clamp(p.x[d], 0.0, L), 1e-12);
    EXPECT_NEAR(p.y[b], std::clamp(p.y[d], 0.0, L), 1e-12);
    EXPECT_NEAR(p.z[b], std::clamp(p.z[d], 0.0, L), 1e-12);
    EXPECT_EQ(p.group[d], p.group[b]);
    // At most dummy_layers spacings out along each axis.
    EXPECT_LE(std::max({std::abs(p.x[d] - p.x[b]), std::abs(p.y[d] - p.y[b]), std::abs(p.z[d] - p.z[b])}),
              g.dummy_layers * p.dx + 1e-12);
  }
}

TEST(LidDrivenCube, EveryRowHasTheWholeLatticeStencil) {
  // At h = 1.2 dx the support (3 dx, open) holds the 92 lattice offsets with
  // 0 < i^2 + j^2 + k^2 < 9 (tests/test_operators_3d.cpp). With 4 dummy layers
  // every fluid and wall particle, edges and corners too, sees all 92: a hole
  // in the layers, or an unfilled edge or corner, would show as fewer.
  CavityGeometry g;
  g.n = 6;
  const ParticleSet p = make_lid_driven_cube(g);
  const NeighbourPairs pairs = find_neighbour_pairs(p, 1.2);
  // (The 6 offsets at exactly 3 dx = 2.5 h are in or out by round-off, as in
  // 2-D: counted apart.)
  const auto inner_pairs = [](const ParticleSet& set, const NeighbourPairs& found, std::size_t a) {
    std::size_t inner = 0;
    for (std::size_t e = found.offset[a]; e < found.offset[a + 1]; ++e) {
      const double q2 = found.r[e] * found.r[e] / (set.dx * set.dx);
      inner += q2 < 8.5 ? 1 : 0;
      EXPECT_LT(q2, 9 + 1e-9);
    }
    return inner;
  };
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] == ParticleKind::dummy) continue;
    EXPECT_EQ(inner_pairs(p, pairs, a), 92u) << to_string(p.kind[a]) << " at (" << p.x[a] << ", " << p.y[a] << ", "
                                             << p.z[a] << ")";
  }
  // With one layer a wall corner's support is cut (its offsets of 2 dx reach
  // past the layer): the test can fail.
  g.dummy_layers = 1;
  const ParticleSet thin = make_lid_driven_cube(g);
  const NeighbourPairs cut = find_neighbour_pairs(thin, 1.2);
  EXPECT_LT(inner_pairs(thin, cut, 0), 92u);  // particle 0: the corner (0, 0, 0)
}

TEST(LidDrivenCube, BadSizesAreRefused) {
  CavityGeometry g;
  g.n = 1;
  EXPECT_THROW(make_lid_driven_cube(g), std::invalid_argument);
  g.n = 8;
  g.dummy_layers = 0;
  EXPECT_THROW(make_lid_driven_cube(g), std::invalid_argument);
  g.dummy_layers = 4;
  g.length = -1;
  EXPECT_THROW(make_lid_driven_cube(g), std::invalid_argument);
}

}  // namespace
}  // namespace eisph
