// Tests of the cavity geometry and of the wall boundary: particle counts,
// dummy links, lid velocity, the copy and mirror dummy-velocity rules, and the
// pressure prolongation.
#include "boundary/boundary_conditions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "geometry/cavity.hpp"

namespace eisph {
namespace {

CavityGeometry cavity(int n, bool corners_move_with_lid = false, double lid = 1.0) {
  CavityGeometry g;
  g.n = n;
  g.corners_move_with_lid = corners_move_with_lid;
  g.lid_velocity = lid;
  return g;
}

// Lattice index of a particle (positions are i dx exactly, up to the rounding of i * dx).
long node(const ParticleSet& p, double coordinate) { return std::lround(coordinate / p.dx); }

TEST(WallCavity, ParticleCounts) {
  for (const int n : {10, 60}) {
    const ParticleSet p = make_cavity(cavity(n));
    const auto N = static_cast<std::size_t>(n);
    EXPECT_EQ(p.size(), (N + 9) * (N + 9)) << "n = " << n;  // (N+1+2*4)^2
    EXPECT_EQ(p.count(ParticleKind::fluid), (N - 1) * (N - 1));
    EXPECT_EQ(p.count(ParticleKind::boundary), 4 * N);
    EXPECT_EQ(p.count(ParticleKind::dummy), (N + 9) * (N + 9) - (N + 1) * (N + 1));
    EXPECT_DOUBLE_EQ(p.dx, 1.0 / n);
    for (std::size_t a = 0; a < p.size(); ++a) EXPECT_DOUBLE_EQ(p.volume[a], p.dx * p.dx);
  }
  const ParticleSet p60 = make_cavity(cavity(60));
  EXPECT_EQ(p60.size(), 4761u);
  EXPECT_EQ(p60.count(ParticleKind::fluid), 3481u);
  EXPECT_EQ(p60.count(ParticleKind::boundary), 240u);
  EXPECT_EQ(p60.count(ParticleKind::dummy), 1040u);
  CavityGeometry three = cavity(60);
  three.dummy_layers = 3;
  EXPECT_EQ(make_cavity(three).size(), 67u * 67u);

  const BoundaryConditions wb(p60, DummyVelocityRule::copy);
  EXPECT_EQ(wb.unknown_particles().size(), 3721u);  // fluid + boundary
  EXPECT_EQ(wb.pressure_prolongation().rows(), 4761);
  EXPECT_EQ(wb.pressure_prolongation().cols(), 3721);
  EXPECT_EQ(wb.unknown_rows().rows(), 3721);
  EXPECT_EQ(wb.unknown_rows().cols(), 4761);
}

TEST(WallCavity, KindsFollowTheLattice) {
  const int n = 10;
  const ParticleSet p = make_cavity(cavity(n));
  for (std::size_t a = 0; a < p.size(); ++a) {
    const long i = node(p, p.x[a]), j = node(p, p.y[a]);
    EXPECT_NEAR(p.x[a], static_cast<double>(i) * p.dx, 1e-15);
    EXPECT_NEAR(p.y[a], static_cast<double>(j) * p.dx, 1e-15);
    const bool inside = i >= 0 && i <= n && j >= 0 && j <= n;
    const bool on_wall = inside && (i == 0 || j == 0 || i == n || j == n);
    const ParticleKind expected = !inside ? ParticleKind::dummy : on_wall ? ParticleKind::boundary : ParticleKind::fluid;
    EXPECT_EQ(p.kind[a], expected) << "(" << i << ", " << j << ")";
  }
}

TEST(WallDummyLinks, EveryDummyLinksToTheNearestBoundaryNode) {
  const int n = 10;
  const ParticleSet p = make_cavity(cavity(n));
  const BoundaryConditions wb(p, DummyVelocityRule::copy);  // throws if a dummy is unlinked
  std::size_t corner_dummies = 0;
  for (std::size_t d = 0; d < p.size(); ++d) {
    if (p.kind[d] != ParticleKind::dummy) {
      EXPECT_EQ(p.link[d], -1);
      continue;
    }
    ASSERT_GE(p.link[d], 0);
    const auto l = static_cast<std::size_t>(p.link[d]);
    ASSERT_EQ(p.kind[l], ParticleKind::boundary) << "dummy " << d;
    const long i = node(p, p.x[d]), j = node(p, p.y[d]);
    EXPECT_EQ(node(p, p.x[l]), std::clamp(i, 0L, static_cast<long>(n)));
    EXPECT_EQ(node(p, p.y[l]), std::clamp(j, 0L, static_cast<long>(n)));
    // Brute force: the link is the unique nearest boundary particle.
    const double to_link = std::hypot(p.x[d] - p.x[l], p.y[d] - p.y[l]);
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (p.kind[b] != ParticleKind::boundary || b == l) continue;
      // Lattice distances differ by at least ~0.1 dx when they differ at all.
      EXPECT_GT(std::hypot(p.x[d] - p.x[b], p.y[d] - p.y[b]), to_link + 0.1 * p.dx) << "dummy " << d << ", b " << b;
    }
    if ((i < 0 || i > n) && (j < 0 || j > n)) {
      ++corner_dummies;
      const long ci = i < 0 ? 0 : n, cj = j < 0 ? 0 : n;
      EXPECT_EQ(node(p, p.x[l]), ci);
      EXPECT_EQ(node(p, p.y[l]), cj);
    }
  }
  EXPECT_EQ(corner_dummies, 4u * 4u * 4u);  // 4 layers x 4 layers at each corner
}

TEST(WallDummyLinks, UnlinkedDummyIsRejected) {
  ParticleSet p = make_cavity(cavity(6));
  const auto d = static_cast<std::size_t>(std::find(p.kind.begin(), p.kind.end(), ParticleKind::dummy) - p.kind.begin());
  p.link[d] = -1;
  EXPECT_THROW(BoundaryConditions(p, DummyVelocityRule::copy), std::runtime_error);
  // Linked to a fluid particle: also rejected.
  p.link[d] = static_cast<int>(std::find(p.kind.begin(), p.kind.end(), ParticleKind::fluid) - p.kind.begin());
  EXPECT_THROW(BoundaryConditions(p, DummyVelocityRule::copy), std::runtime_error);
}

// Wall velocities, and the copy rule after apply_velocity on fields filled with a marker.
void check_lid(bool corners_move_with_lid) {
  const int n = 10;
  const double lid = 1.5, marker = 7.25;
  const ParticleSet p = make_cavity(cavity(n, corners_move_with_lid, lid));
  // The wall velocity of boundary node (i, j): the lid j = N, its corners only if they move with it.
  const auto wall_u = [&](long i, long j) {
    const bool corner = i == 0 || i == n;
    return j == n && (!corner || corners_move_with_lid) ? lid : 0.0;
  };
  const BoundaryConditions wb(p, DummyVelocityRule::copy);
  Eigen::VectorXd u = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(p.size()), marker), v = u;
  wb.apply_velocity(u, v);
  std::size_t moving = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const auto e = static_cast<Eigen::Index>(a);
    const long i = node(p, p.x[a]), j = node(p, p.y[a]);
    switch (p.kind[a]) {
      case ParticleKind::inlet:
      case ParticleKind::outlet:
        ADD_FAILURE() << "the cavity has no inlet or outlet";
        break;
      case ParticleKind::fluid:
        EXPECT_EQ(u[e], marker);  // untouched
        EXPECT_EQ(v[e], marker);
        break;
      case ParticleKind::boundary:
        EXPECT_EQ(p.prescribed_u[a], wall_u(i, j)) << "(" << i << ", " << j << ")";
        EXPECT_EQ(p.prescribed_v[a], 0.0);
        EXPECT_EQ(u[e], wall_u(i, j)) << "(" << i << ", " << j << ")";
        EXPECT_EQ(v[e], 0.0);
        if (p.prescribed_u[a] != 0) ++moving;
        break;
      case ParticleKind::dummy: {
        // Copy rule: u_dummy = u_wall(link).
        const auto l = static_cast<std::size_t>(p.link[a]);
        EXPECT_EQ(u[e], wall_u(node(p, p.x[l]), node(p, p.y[l]))) << "(" << i << ", " << j << ")";
        EXPECT_EQ(v[e], 0.0) << "(" << i << ", " << j << ")";
        EXPECT_EQ(p.prescribed_u[a], 0.0);
        break;
      }
    }
    if (p.kind[a] == ParticleKind::fluid) {
      EXPECT_EQ(p.prescribed_u[a], 0.0);
    }
  }
  // N-1 lid particles, or N+1 with the corners.
  EXPECT_EQ(moving, corners_move_with_lid ? static_cast<std::size_t>(n + 1) : static_cast<std::size_t>(n - 1));
}

TEST(WallLid, CornersAtRestByDefault) { check_lid(false); }
TEST(WallLid, CornersMoveWithLid) { check_lid(true); }

TEST(WallMirror, OddExtensionBelowTheBottomWall) {
  // u = b y and v = c y vanish on the bottom wall; the mirror rule
  // u_d = 2 u_wall - u(x_m) = -u(x_m) must give exactly the odd extension
  // u_d = b y_d (y_m = -y_d bitwise, so equality is exact).
  const int n = 10;
  const double b = 0.8, c = -0.35;
  const ParticleSet p = make_cavity(cavity(n));
  const BoundaryConditions wb(p, DummyVelocityRule::mirror);
  ASSERT_EQ(wb.rule(), DummyVelocityRule::mirror);
  Eigen::VectorXd u(static_cast<Eigen::Index>(p.size())), v(u.size());
  for (std::size_t a = 0; a < p.size(); ++a) {
    u[static_cast<Eigen::Index>(a)] = b * p.y[a];
    v[static_cast<Eigen::Index>(a)] = c * p.y[a];
  }
  const Eigen::VectorXd u0 = u, v0 = v;
  wb.apply_velocity(u, v);
  std::size_t checked = 0;
  for (std::size_t d = 0; d < p.size(); ++d) {
    if (p.kind[d] != ParticleKind::dummy || node(p, p.y[d]) >= 0) continue;
    const auto e = static_cast<Eigen::Index>(d);
    // The particle at the mirror point 2 x_link - x_d (a fluid particle: j_m = -j_d <= 4 < n).
    const auto l = static_cast<std::size_t>(p.link[d]);
    const long im = 2 * node(p, p.x[l]) - node(p, p.x[d]), jm = -node(p, p.y[d]);
    std::size_t m = p.size();
    for (std::size_t a = 0; a < p.size(); ++a)
      if (p.kind[a] != ParticleKind::dummy && node(p, p.x[a]) == im && node(p, p.y[a]) == jm) m = a;
    ASSERT_LT(m, p.size());
    if (im == 0 || im == n) {
      // Below a side wall (i = 0, N) the mirror point is a side-wall particle,
      // at rest (not b y): u_d = 2 * 0 - 0.
      ASSERT_EQ(p.kind[m], ParticleKind::boundary);
      EXPECT_EQ(u[e], 0.0) << "dummy " << d;
      EXPECT_EQ(v[e], 0.0) << "dummy " << d;
      continue;
    }
    ASSERT_EQ(p.kind[m], ParticleKind::fluid);
    EXPECT_EQ(u[e], -u0[static_cast<Eigen::Index>(m)]) << "dummy " << d;
    EXPECT_EQ(v[e], -v0[static_cast<Eigen::Index>(m)]) << "dummy " << d;
    EXPECT_EQ(u[e], b * p.y[d]) << "dummy " << d;
    EXPECT_EQ(v[e], c * p.y[d]) << "dummy " << d;
    ++checked;
  }
  // 4 layers below the wall, corner blocks included, except the 2 side-wall columns.
  EXPECT_EQ(checked, 4u * static_cast<std::size_t>(n + 7));
}

TEST(WallMirror, LinearExtensionThroughTheLidVelocity) {
  // u = U + b (y - L) takes the lid velocity U on the lid; above the lid
  // (0 < i < N) the mirror rule continues it linearly: u_d = U + b (y_d - L).
  const int n = 10;
  const double lid = 1.5, b = 2.0;
  const ParticleSet p = make_cavity(cavity(n, false, lid));
  const BoundaryConditions wb(p, DummyVelocityRule::mirror);
  Eigen::VectorXd u(static_cast<Eigen::Index>(p.size())), v = Eigen::VectorXd::Zero(u.size());
  for (std::size_t a = 0; a < p.size(); ++a) u[static_cast<Eigen::Index>(a)] = lid + b * (p.y[a] - 1.0);
  wb.apply_velocity(u, v);
  std::size_t checked = 0;
  for (std::size_t d = 0; d < p.size(); ++d) {
    const long i = node(p, p.x[d]), j = node(p, p.y[d]);
    if (p.kind[d] != ParticleKind::dummy || j <= n || i <= 0 || i >= n) continue;
    // Round-off of y - L and of 2U - u_m (values O(1)): a few ulps.
    EXPECT_NEAR(u[static_cast<Eigen::Index>(d)], lid + b * (p.y[d] - 1.0), 1e-14) << "dummy " << d;
    EXPECT_EQ(v[static_cast<Eigen::Index>(d)], 0.0);
    ++checked;
  }
  EXPECT_EQ(checked, 4u * static_cast<std::size_t>(n - 1));
}

TEST(WallMirror, OffLatticeMirrorPointIsInterpolated) {
  // A flat wall y = 0 on a lattice, and one dummy off the lattice, below the
  // wall particle at the origin: its mirror point (-0.3 dx, dx) has no
  // particle, so the rule interpolates there (MLS, exact for linear fields).
  ParticleSet p;
  p.dx = 0.1;
  int wall = -1;
  for (int j = 0; j <= 6; ++j)
    for (int i = -6; i <= 6; ++i) {
      const int a = p.add(i * p.dx, j * p.dx, p.dx * p.dx, j == 0 ? ParticleKind::boundary : ParticleKind::fluid);
      if (j == 0) p.prescribed_u[static_cast<std::size_t>(a)] = 1.0 + 2.0 * i * p.dx;  // the field below, on the wall
      if (i == 0 && j == 0) wall = a;
    }
  const int d = p.add(0.3 * p.dx, -p.dx, p.dx * p.dx, ParticleKind::dummy);
  p.link[static_cast<std::size_t>(d)] = wall;
  const BoundaryConditions bc(p, DummyVelocityRule::mirror);
  EXPECT_EQ(bc.interpolated_mirror_points(), 1u);
  const auto n = static_cast<Eigen::Index>(p.size());
  Eigen::VectorXd u(n), v = Eigen::VectorXd::Zero(n);
  for (Eigen::Index a = 0; a < n; ++a) u[a] = 1.0 + 2.0 * p.x[static_cast<std::size_t>(a)] + 3.0 * p.y[static_cast<std::size_t>(a)];
  bc.apply_velocity(u, v);
  const double mirror_value = 1.0 + 2.0 * (-0.03) + 3.0 * 0.1;  // u at (-0.3 dx, dx)
  EXPECT_NEAR(u[d], 2.0 * 1.0 - mirror_value, 1e-10);
}

TEST(WallPressure, ProlongationCopiesTheLinkedUnknown) {
  const int n = 10;
  const ParticleSet p = make_cavity(cavity(n));
  const BoundaryConditions wb(p, DummyVelocityRule::mirror);
  const auto& unknowns = wb.unknown_particles();
  const auto& unknown_of = wb.unknown_of_particle();
  ASSERT_EQ(unknown_of.size(), p.size());
  ASSERT_EQ(unknowns.size(), p.count(ParticleKind::fluid) + p.count(ParticleKind::boundary));
  for (std::size_t k = 0; k < unknowns.size(); ++k) {
    const auto a = static_cast<std::size_t>(unknowns[k]);
    EXPECT_NE(p.kind[a], ParticleKind::dummy);
    EXPECT_EQ(unknown_of[a], static_cast<int>(k));
    if (k > 0) {
      EXPECT_LT(unknowns[k - 1], unknowns[k]);  // in particle order
    }
  }
  Eigen::VectorXd q(static_cast<Eigen::Index>(unknowns.size()));
  for (Eigen::Index k = 0; k < q.size(); ++k) q[k] = std::sin(1.3 * static_cast<double>(k)) + 2.0;  // distinct values
  const Eigen::VectorXd pressure = wb.pressure_prolongation() * q;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const auto e = static_cast<Eigen::Index>(a);
    EXPECT_EQ(wb.pressure_prolongation().row(e).nonZeros(), 1);
    if (p.kind[a] == ParticleKind::dummy) {
      EXPECT_EQ(unknown_of[a], -1);
      EXPECT_EQ(pressure[e], pressure[p.link[a]]) << "dummy " << a;  // p_dummy = p_link (exact copy)
    } else {
      EXPECT_EQ(pressure[e], q[unknown_of[a]]);
    }
  }
  // S P = I: restricting the prolongation gives the unknowns back.
  const Eigen::VectorXd back = wb.unknown_rows() * pressure;
  EXPECT_EQ((back - q).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// A flat wall y = 0 (particles i dx, -6 <= i <= 6), fluid above up to 8 dx,
// and three dummy layers below, each linked to the wall particle above it
// (the lattice's own mirror and second points: no interpolation).
struct FlatWall {
  ParticleSet p;
  std::vector<int> dummies;
};
template <class Field>
FlatWall flat_wall(Field field) {
  FlatWall w;
  w.p.dx = 0.1;
  std::vector<int> wall_of(13, -1);
  for (int j = 0; j <= 8; ++j)
    for (int i = -6; i <= 6; ++i) {
      const double x = i * w.p.dx, y = j * w.p.dx;
      const int a = w.p.add(x, y, w.p.dx * w.p.dx, j == 0 ? ParticleKind::boundary : ParticleKind::fluid);
      if (j == 0) {
        w.p.prescribed_u[static_cast<std::size_t>(a)] = field(x, 0.0);
        wall_of[static_cast<std::size_t>(i + 6)] = a;
      }
    }
  for (int j = -3; j <= -1; ++j)
    for (int i = -6; i <= 6; ++i) {
      const int d = w.p.add(i * w.p.dx, j * w.p.dx, w.p.dx * w.p.dx, ParticleKind::dummy);
      w.p.link[static_cast<std::size_t>(d)] = wall_of[static_cast<std::size_t>(i + 6)];
      w.dummies.push_back(d);
    }
  return w;
}

TEST(WallQuadratic, DummiesContinueAQuadraticField) {
  // u = 1 + 0.3 x - 0.7 y + 2 x^2 - 1.1 x y + 0.9 y^2: the quadratic rule's
  // u_d = 3 u_l - 3 u(x_m) + u(x_2m) is the Lagrange extrapolation along the
  // normal, exact for it (to round-off, values O(1)); the mirror rule is off
  // by u_yy y_d^2 = 1.8 y_d^2 (at least 0.018 here), which the test also checks.
  const auto field = [](double x, double y) { return 1 + 0.3 * x - 0.7 * y + 2 * x * x - 1.1 * x * y + 0.9 * y * y; };
  const FlatWall w = flat_wall(field);
  const auto n = static_cast<Eigen::Index>(w.p.size());
  for (const DummyVelocityRule rule : {DummyVelocityRule::quadratic, DummyVelocityRule::mirror}) {
    const BoundaryConditions bc(w.p, rule);
    EXPECT_EQ(bc.interpolated_mirror_points(), 0u);
    Eigen::VectorXd u(n), v = Eigen::VectorXd::Zero(n);
    for (Eigen::Index a = 0; a < n; ++a) u[a] = field(w.p.x[static_cast<std::size_t>(a)], w.p.y[static_cast<std::size_t>(a)]);
    bc.apply_velocity(u, v);
    for (const int d : w.dummies) {
      const auto ud = static_cast<std::size_t>(d);
      const double exact = field(w.p.x[ud], w.p.y[ud]);
      if (rule == DummyVelocityRule::quadratic) EXPECT_NEAR(u[d], exact, 1e-12) << "dummy " << d;
      else EXPECT_NEAR(u[d], exact - 1.8 * w.p.y[ud] * w.p.y[ud], 1e-12) << "dummy " << d;
    }
  }
}

TEST(WallQuadratic, OffLatticePointsAreInterpolated) {
  // One dummy off the lattice below the wall particle at the origin, at
  // (0.3 dx, -dx): its points (-0.3 dx, dx) and (-0.6 dx, 2 dx) are
  // interpolated by MLS, exact for quadratics, so the rule stays exact.
  const auto field = [](double x, double y) { return 0.5 - 1.2 * x + 0.4 * y + 1.5 * x * x + 0.8 * x * y - 2.5 * y * y; };
  FlatWall w = flat_wall(field);
  int origin = -1;
  for (std::size_t a = 0; a < w.p.size(); ++a)
    if (w.p.kind[a] == ParticleKind::boundary && std::abs(w.p.x[a]) < 1e-12) origin = static_cast<int>(a);
  const int d = w.p.add(0.3 * w.p.dx, -w.p.dx, w.p.dx * w.p.dx, ParticleKind::dummy);
  w.p.link[static_cast<std::size_t>(d)] = origin;
  const BoundaryConditions bc(w.p, DummyVelocityRule::quadratic);
  EXPECT_EQ(bc.interpolated_mirror_points(), 2u);
  const auto n = static_cast<Eigen::Index>(w.p.size());
  Eigen::VectorXd u(n), v = Eigen::VectorXd::Zero(n);
  for (Eigen::Index a = 0; a < n; ++a) u[a] = field(w.p.x[static_cast<std::size_t>(a)], w.p.y[static_cast<std::size_t>(a)]);
  bc.apply_velocity(u, v);
  EXPECT_NEAR(u[d], field(0.3 * w.p.dx, -w.p.dx), 1e-10);
}

TEST(WallPressureNeumann, DummiesContinueAPressureWithTheWallGradient) {
  // p = 2 + 0.4 x + g y + 1.3 x^2 - 0.6 x y + k y^2 with the wall's gradient
  // grad p(x, 0) = (0.4 + 2.6 x, g - 0.6 x): the Neumann rule
  // p_d = p(x_m) - (x_m - x_d) . grad p_l is exact for it; the copy rule
  // gives p_l instead.
  const double g = -1.7, k = 0.8;
  const auto field = [&](double x, double y) { return 2 + 0.4 * x + g * y + 1.3 * x * x - 0.6 * x * y + k * y * y; };
  const FlatWall w = flat_wall([](double, double) { return 0.0; });
  const BoundaryConditions bc(w.p, DummyVelocityRule::quadratic, OutletPressure::extrapolate, 0, WallPressure::neumann);
  ASSERT_EQ(bc.wall_pressure(), WallPressure::neumann);
  const auto& links = bc.neumann_links();
  ASSERT_EQ(links.size(), 13u);  // every wall particle has dummies below it
  const auto& unknowns = bc.unknown_particles();
  Eigen::VectorXd q(static_cast<Eigen::Index>(unknowns.size()));
  for (std::size_t j = 0; j < unknowns.size(); ++j) {
    const auto a = static_cast<std::size_t>(unknowns[j]);
    q[static_cast<Eigen::Index>(j)] = field(w.p.x[a], w.p.y[a]);
  }
  Eigen::VectorXd p = bc.pressure_prolongation() * q + bc.pressure_offset();
  Eigen::VectorXd gx(static_cast<Eigen::Index>(links.size())), gy(gx.size());
  for (std::size_t j = 0; j < links.size(); ++j) {
    const double x = w.p.x[static_cast<std::size_t>(links[j])];
    gx[static_cast<Eigen::Index>(j)] = 0.4 + 2.6 * x;
    gy[static_cast<Eigen::Index>(j)] = g - 0.6 * x;
  }
  bc.add_wall_pressure(p, gx, gy);
  for (const int d : w.dummies) {
    const auto ud = static_cast<std::size_t>(d);
    EXPECT_NEAR(p[d], field(w.p.x[ud], w.p.y[ud]), 1e-12) << "dummy " << d;
  }
}

}  // namespace
}  // namespace eisph
