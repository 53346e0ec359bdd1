// Tests of the channel particle generator (geometry/channel.hpp): the cavity
// reproduced on top of it, the duct's curved wall, a cylinder in a channel,
// periodic Couette plates, a backward-facing step, and impossible input.
#include "geometry/channel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <map>
#include <tuple>
#include <vector>

#include "geometry/cavity.hpp"

namespace eisph {
namespace {

constexpr double pi = 3.14159265358979323846;

// The lattice cavity generator as it was before make_cavity moved onto
// make_channel (commit 32cf1cb), kept as the reference the new one must match.
ParticleSet legacy_cavity(const CavityGeometry& g) {
  ParticleSet particles;
  const int n = g.n, layers = g.dummy_layers;
  const double dx = g.length / n;
  particles.dx = dx;
  const int side = n + 1 + 2 * layers;
  std::vector<int> index(static_cast<std::size_t>(side * side), -1);
  const auto node = [&](int i, int j) -> int& {
    return index[static_cast<std::size_t>((j + layers) * side + (i + layers))];
  };
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const bool on_wall = i == 0 || j == 0 || i == n || j == n;
      const int a = particles.add(i * dx, j * dx, dx * dx, on_wall ? ParticleKind::boundary : ParticleKind::fluid);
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

// A particle as a comparable record: lattice indices of its position and of its
// link's, kind, volume, prescribed u. Positions are compared to 1e-12 by
// checking that they are within 1e-12 of the lattice node they round to.
using Record = std::tuple<long, long, int, long, long, double, double>;
std::vector<Record> records(const ParticleSet& p, double tolerance) {
  std::vector<Record> out;
  const auto idx = [&](double c) {
    const long i = std::lround(c / p.dx);
    EXPECT_NEAR(c, static_cast<double>(i) * p.dx, tolerance);
    return i;
  };
  for (std::size_t a = 0; a < p.size(); ++a) {
    long li = -1000, lj = -1000;
    if (p.link[a] >= 0) {
      li = idx(p.x[static_cast<std::size_t>(p.link[a])]);
      lj = idx(p.y[static_cast<std::size_t>(p.link[a])]);
    }
    out.emplace_back(idx(p.x[a]), idx(p.y[a]), static_cast<int>(p.kind[a]), li, lj, p.volume[a], p.prescribed_u[a]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same_cavity(const ParticleSet& made, const ParticleSet& reference) {
  ASSERT_EQ(made.size(), reference.size());
  EXPECT_DOUBLE_EQ(made.dx, reference.dx);
  const std::vector<Record> a = records(made, 1e-12), b = records(reference, 1e-12);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::get<0>(a[k]), std::get<0>(b[k])) << k;
    EXPECT_EQ(std::get<1>(a[k]), std::get<1>(b[k])) << k;
    EXPECT_EQ(std::get<2>(a[k]), std::get<2>(b[k])) << "kind at (" << std::get<0>(a[k]) << ", " << std::get<1>(a[k]) << ")";
    EXPECT_EQ(std::get<3>(a[k]), std::get<3>(b[k])) << "link at (" << std::get<0>(a[k]) << ", " << std::get<1>(a[k]) << ")";
    EXPECT_EQ(std::get<4>(a[k]), std::get<4>(b[k])) << "link at (" << std::get<0>(a[k]) << ", " << std::get<1>(a[k]) << ")";
    // Volumes are dx^2 up to rounding: each is a product of dx and an exact spacing.
    EXPECT_DOUBLE_EQ(std::get<5>(a[k]), std::get<5>(b[k]));
    EXPECT_EQ(std::get<6>(a[k]), std::get<6>(b[k])) << "u at (" << std::get<0>(a[k]) << ", " << std::get<1>(a[k]) << ")";
  }
}

TEST(ChannelCavity, ReproducesTheLatticeCavity) {
  for (const int n : {10, 60})
    for (const bool corners_move : {false, true})
      for (const int layers : {4, 3}) {
        SCOPED_TRACE("n = " + std::to_string(n) + ", corners move " + std::to_string(corners_move) +
                     ", layers " + std::to_string(layers));
        CavityGeometry g;
        g.n = n;
        g.lid_velocity = 1.5;
        g.dummy_layers = layers;
        g.corners_move_with_lid = corners_move;
        const ParticleSet reference = legacy_cavity(g);
        const ParticleSet channel = make_channel(cavity_channel(g));
        expect_same_cavity(channel, reference);
        expect_same_cavity(make_cavity(g), reference);
        const auto N = static_cast<std::size_t>(n), L = static_cast<std::size_t>(layers);
        EXPECT_EQ(channel.size(), (N + 1 + 2 * L) * (N + 1 + 2 * L));
        EXPECT_EQ(channel.count(ParticleKind::fluid), (N - 1) * (N - 1));
        EXPECT_EQ(channel.count(ParticleKind::boundary), 4 * N);
        // Fluid, then boundary, then dummies.
        for (std::size_t a = 1; a < channel.size(); ++a)
          EXPECT_LE(static_cast<int>(channel.kind[a - 1]) % 3, static_cast<int>(channel.kind[a]) % 3);
      }
}


// ---------------------------------------------------------------------------
// Helpers for the channel cases.

ScalarFunction constant(double c) {
  return [c](double) { return c; };
}

std::size_t count_group(const ParticleSet& p, ParticleKind k, int group) {
  std::size_t n = 0;
  for (std::size_t a = 0; a < p.size(); ++a) n += p.kind[a] == k && p.group[a] == group;
  return n;
}

// Distance from q to the graph of f, independent of the generator's search: a
// dense scan (1000 samples per dx over q.x +- 1.5 dx, enough for distances
// below the dx these tests ask about) refined by golden section, converged to
// ~1e-15 m. Its error is far below the 1e-9 dx tolerance.
double graph_distance(const ScalarFunction& f, double qx, double qy, double dx, double x_lo, double x_hi) {
  const auto g = [&](double x) { return std::hypot(x - qx, f(x) - qy); };
  const double a0 = std::max(x_lo, qx - 1.5 * dx), b0 = std::min(x_hi, qx + 1.5 * dx);
  const int n = 3000;
  double best = g(a0), bx = a0;
  for (int k = 1; k <= n; ++k) {
    const double x = a0 + (b0 - a0) * k / n;
    if (g(x) < best) best = g(x), bx = x;
  }
  const double h = (b0 - a0) / n;
  double a = std::max(a0, bx - h), b = std::min(b0, bx + h);
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 100; ++it) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (g(c) < g(d)) b = d; else a = c;
  }
  return std::min(best, g(0.5 * (a + b)));
}

// Largest distance from a point of a fine sample (spacing dx/7, offset so it
// never sits on the lattice) of {x_lo < x < x_hi, lower(x) < y < upper(x)} to
// the nearest fluid or boundary-type particle.
double largest_gap(const ParticleSet& p, const ScalarFunction& lower, const ScalarFunction& upper, double x_lo,
                   double x_hi, double y_lo, double y_hi) {
  const double dx = p.dx, h = dx / 7;
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells;
  for (std::size_t a = 0; a < p.size(); ++a)
    if (p.kind[a] == ParticleKind::fluid || on_boundary(p.kind[a]))
      cells[{std::lround(std::floor(p.x[a] / dx)), std::lround(std::floor(p.y[a] / dx))}].push_back(a);
  double worst = 0;
  for (double x = x_lo + 0.31 * h; x < x_hi; x += h)
    for (double y = y_lo + 0.37 * h; y < y_hi; y += h) {
      if (y <= lower(x) || y >= upper(x)) continue;
      double nearest = 1e300;
      const long cx = std::lround(std::floor(x / dx)), cy = std::lround(std::floor(y / dx));
      for (long i = cx - 2; i <= cx + 2; ++i)
        for (long j = cy - 2; j <= cy + 2; ++j) {
          const auto it = cells.find({i, j});
          if (it == cells.end()) continue;
          for (const std::size_t a : it->second) nearest = std::min(nearest, std::hypot(p.x[a] - x, p.y[a] - y));
        }
      worst = std::max(worst, nearest);
    }
  return worst;
}

void print_counts(const ParticleSet& p, const char* name) {
  std::printf("%s: %zu particles: fluid %zu, boundary %zu, inlet %zu, outlet %zu, dummy %zu\n", name, p.size(),
              p.count(ParticleKind::fluid), p.count(ParticleKind::boundary), p.count(ParticleKind::inlet),
              p.count(ParticleKind::outlet), p.count(ParticleKind::dummy));
}

// Every dummy links to a boundary-type particle (earlier in the set) and shares its group.
void expect_links(const ParticleSet& p) {
  for (std::size_t d = 0; d < p.size(); ++d) {
    if (p.kind[d] != ParticleKind::dummy) {
      EXPECT_EQ(p.link[d], -1);
      continue;
    }
    ASSERT_GE(p.link[d], 0);
    ASSERT_LT(static_cast<std::size_t>(p.link[d]), d);
    const auto l = static_cast<std::size_t>(p.link[d]);
    EXPECT_TRUE(on_boundary(p.kind[l])) << "dummy " << d;
    EXPECT_EQ(p.group[d], p.group[l]);
    EXPECT_GT(p.volume[d], 0.0);
  }
}

// ---------------------------------------------------------------------------
// The duct of the cases: a cosine bump on the lower wall, inlet and outlet.

constexpr double duct_d = 0.1, duct_a = 0.05;
double duct_lower(double x) {
  return std::abs(x - 0.3) <= 0.1 ? 0.5 * duct_a * (1 + std::cos(2 * pi * (x - 0.3) / 0.2)) : 0.0;
}
double duct_inlet_u(double y) { return 6 * 0.3 * y * (duct_d - y) / (duct_d * duct_d); }

ChannelGeometry duct(double dx) {
  ChannelGeometry g;
  g.dx = dx;
  g.x_min = 0;
  g.x_max = 1.0;
  g.lower.shape.y_of_x = duct_lower;
  g.lower.shape.breaks = {0.2, 0.4};
  g.upper.shape.y_of_x = constant(duct_d);
  g.left.kind = EndKind::inlet;
  g.left.inlet_u = duct_inlet_u;
  g.left.inlet_v = constant(0.0);
  g.right.kind = EndKind::outlet;
  g.right.pressure = 0;
  return g;
}

TEST(ChannelDuct, CurvedWallLeavesNoParticleTooCloseAndNoGap) {
  const double dx = 0.005;
  ParticleSet p = make_channel(duct(dx));
  print_counts(p, "duct dx = 0.005");
  // duct dx = 0.005: 5887 particles: fluid 3577, boundary 408, inlet 19, outlet 19, dummy 1864
  // (boundary: lower 40 + 46 + 120 + 1 = 207 with its two corners, upper 201)
  EXPECT_EQ(p.count(ParticleKind::boundary), 408u);
  EXPECT_EQ(p.count(ParticleKind::inlet), 19u);
  EXPECT_EQ(p.count(ParticleKind::outlet), 19u);
  EXPECT_DOUBLE_EQ(p.dx, dx);
  EXPECT_EQ(p.period_x, 0.0);
  expect_links(p);
  const int lower = p.group_index("lower"), upper = p.group_index("upper");
  EXPECT_EQ(p.group_names.size(), 4u);

  for (std::size_t a = 0; a < p.size(); ++a) {
    const double x = p.x[a], y = p.y[a];
    if (p.kind[a] == ParticleKind::fluid) {
      // Not in the solid, and at least 0.5 dx from the walls and ends (1e-9 dx:
      // the generator's tolerance; graph_distance is accurate to ~1e-15 m).
      EXPECT_GT(y, duct_lower(x));
      EXPECT_LT(y, duct_d);
      const double d = std::min({graph_distance(duct_lower, x, y, dx, 0.0, 1.0), duct_d - y, x, 1.0 - x});
      EXPECT_GE(d, 0.5 * dx - 1e-9 * dx) << "fluid at (" << x << ", " << y << ")";
      EXPECT_DOUBLE_EQ(p.volume[a], dx * dx);
    } else if (p.kind[a] == ParticleKind::dummy) {
      // Outside the fluid (the margin 1e-12 m only absorbs rounding of positions on a boundary line).
      const bool in_fluid = x > 1e-12 && x < 1.0 - 1e-12 && y > duct_lower(x) + 1e-12 && y < duct_d - 1e-12;
      EXPECT_FALSE(in_fluid) << "dummy at (" << x << ", " << y << ")";
    } else {
      EXPECT_TRUE(on_boundary(p.kind[a]));
      EXPECT_NEAR(std::hypot(p.normal_x[a], p.normal_y[a]), 1.0, 1e-12);
      EXPECT_DOUBLE_EQ(p.volume[a], p.ds[a] * dx);
    }
  }

  // Neighbouring boundary particles along each wall: 0.9 to 1.1 dx apart (the
  // arc spacing is length/round(length/dx), within 1/(2n) of dx; chords are shorter
  // than arcs by < 1e-3 relative at this curvature).
  for (const int grp : {lower, upper}) {
    std::vector<std::pair<double, double>> wall;
    for (std::size_t a = 0; a < p.size(); ++a)
      if (on_boundary(p.kind[a]) && p.group[a] == grp) wall.emplace_back(p.x[a], p.y[a]);
    std::sort(wall.begin(), wall.end());
    ASSERT_GT(wall.size(), 200u);
    EXPECT_NEAR(wall.front().first, 0.0, 1e-15);  // the corners belong to the walls
    EXPECT_NEAR(wall.back().first, 1.0, 1e-15);
    for (std::size_t k = 1; k < wall.size(); ++k) {
      const double gap = std::hypot(wall[k].first - wall[k - 1].first, wall[k].second - wall[k - 1].second);
      EXPECT_GE(gap, 0.9 * dx) << "at x = " << wall[k].first;
      EXPECT_LE(gap, 1.1 * dx) << "at x = " << wall[k].first;
    }
    // Flat parts on lattice nodes (1e-12 m: x = x_min + k (b - a)/n rounds to within a few ulp).
    for (const auto& [x, y] : wall) {
      if (grp == lower && x > 0.2 && x < 0.4) {
        EXPECT_NEAR(y, duct_lower(x), 1e-15);  // on the curve
        continue;
      }
      EXPECT_NEAR(x, std::round(x / dx) * dx, 1e-12);
      EXPECT_NEAR(y, std::round(y / dx) * dx, 1e-12);
    }
  }

  // Inlet: the profile, and ds summing to D minus the corners' half spacings.
  double inlet_ds = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != ParticleKind::inlet) continue;
    EXPECT_NEAR(p.x[a], 0.0, 1e-15);
    // the profile scaled to its flux (geometry.left.flux = "exact"): 20 intervals, trapezoid low by 1/20^2
    EXPECT_NEAR(p.prescribed_u[a], duct_inlet_u(p.y[a]) / (1 - 1.0 / 400), 1e-14);
    EXPECT_EQ(p.prescribed_v[a], 0.0);
    EXPECT_EQ(p.normal_x[a], 1.0);
    inlet_ds += p.ds[a];
  }
  EXPECT_NEAR(inlet_ds, duct_d - dx, 1e-12);
  for (std::size_t a = 0; a < p.size(); ++a)
    if (p.kind[a] == ParticleKind::outlet) {
      EXPECT_EQ(p.prescribed_p[a], 0.0);
      EXPECT_EQ(p.normal_x[a], -1.0);
    }

  // No gap. The first fluid row may stand up to (1 + clearance) dx = 1.5 dx
  // from the wall (a node 0.5 dx - epsilon away is dropped, the next is dx
  // further), fluid nodes dx apart along it and wall particles <= 1.1 dx apart:
  // the worst point, midway and between, is sqrt(0.75^2 + 0.55^2) dx = 0.93 dx
  // from both; so 0.75 dx cannot hold on a curved wall and the bound is 0.95 dx.
  // Where the wall lies on the lattice the gap is one lattice cell's half
  // diagonal, dx / sqrt(2).
  const double worst = largest_gap(p, duct_lower, constant(duct_d), 0.0, 1.0, 0.0, duct_d);
  const double worst_flat = std::max(largest_gap(p, duct_lower, constant(duct_d), 0.0, 0.2, 0.0, duct_d),
                                     largest_gap(p, duct_lower, constant(duct_d), 0.4, 1.0, 0.0, duct_d));
  std::printf("duct: largest gap %.4f dx (flat parts %.4f dx)\n", worst / dx, worst_flat / dx);
  EXPECT_LE(worst, 0.95 * dx);
  EXPECT_LE(worst_flat, std::sqrt(0.5) * dx * (1 + 1e-9));
}

// ---------------------------------------------------------------------------
// A cylinder in a channel.

ChannelGeometry cylinder_channel() {
  ChannelGeometry g;
  g.dx = 0.01;
  g.x_min = 0;
  g.x_max = 1.0;
  g.lower.shape.y_of_x = constant(0.0);
  g.upper.shape.y_of_x = constant(0.5);
  g.left.kind = EndKind::inlet;
  g.left.inlet_u = constant(0.2);
  g.right.kind = EndKind::outlet;
  g.bodies.push_back({"cylinder", 0.15, 0.25, 0.05, 0, 0, {}});
  return g;
}

TEST(ChannelCylinder, BodySurfaceAndDummyRings) {
  const ChannelGeometry g = cylinder_channel();
  const double dx = g.dx, r = 0.05, cx = 0.15, cy = 0.25;
  ParticleSet p = make_channel(g);
  print_counts(p, "cylinder dx = 0.01");
  // cylinder dx = 0.01: 6510 particles: fluid 4754, boundary 233, inlet 49, outlet 49, dummy 1425
  // (boundary: lower 101, upper 101, cylinder 31)
  EXPECT_EQ(p.count(ParticleKind::boundary), 233u);
  EXPECT_EQ(p.count(ParticleKind::inlet), 49u);
  expect_links(p);
  const int body = p.group_index("cylinder");
  EXPECT_EQ(p.group_names.size(), 5u);
  EXPECT_EQ(count_group(p, ParticleKind::boundary, body), 31u);  // round(2 pi 0.05 / 0.01) = round(31.4)
  double ds = 0;
  std::size_t front = 0;
  std::map<int, std::size_t> per_layer;
  double dummy_volume = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const double rad = std::hypot(p.x[a] - cx, p.y[a] - cy);
    if (p.kind[a] == ParticleKind::fluid) {
      EXPECT_GE(rad - r, 0.5 * dx - 1e-9 * dx) << "fluid at (" << p.x[a] << ", " << p.y[a] << ")";
      continue;
    }
    if (p.group[a] != body) continue;
    if (p.kind[a] == ParticleKind::boundary) {
      EXPECT_NEAR(rad, r, 1e-12);  // c + r (cos, sin): a few ulp of 0.25
      EXPECT_NEAR(p.normal_x[a], (p.x[a] - cx) / rad, 1e-12);
      EXPECT_NEAR(p.normal_y[a], (p.y[a] - cy) / rad, 1e-12);
      ds += p.ds[a];
      front += std::hypot(p.x[a] - (cx - r), p.y[a] - cy) < 1e-12;
    } else {
      ASSERT_EQ(p.kind[a], ParticleKind::dummy);
      const double k = (r - rad) / dx;
      EXPECT_NEAR(k, std::round(k), 1e-9);  // at r - k dx (1e-11 m: positions are sums of O(0.1) terms)
      EXPECT_GE(std::round(k), 1.0);
      EXPECT_LE(std::round(k), 4.0);
      ++per_layer[static_cast<int>(std::round(k))];
      dummy_volume += p.volume[a];
      const auto l = static_cast<std::size_t>(p.link[a]);
      EXPECT_EQ(p.group[l], body);
      // Along the link's normal, k dx deep.
      EXPECT_NEAR(p.x[a], p.x[l] - std::round(k) * dx * p.normal_x[l], 1e-12);
      EXPECT_NEAR(p.y[a], p.y[l] - std::round(k) * dx * p.normal_y[l], 1e-12);
    }
  }
  EXPECT_NEAR(ds, 2 * pi * r, 1e-12);
  EXPECT_EQ(front, 1u);
  // Four full rings of 31 (a body's own rings are not thinned by the duplicate
  // rule, though on the inner ones the points are 0.41 dx and 0.20 dx apart),
  // whose volumes dx * (chord to the neighbours) fill the annulus from r - 4.5 dx
  // to r - 0.5 dx: 2 pi dx sum_k (r - k dx) exactly with arcs; the chords are
  // shorter by sin(pi/31)/(pi/31) = 0.9983.
  const double annulus = pi * ((r - 0.5 * dx) * (r - 0.5 * dx) - (r - 4.5 * dx) * (r - 4.5 * dx));
  std::printf("cylinder dummies per layer: %zu %zu %zu %zu, volume %.6g (annulus: %.6g)\n", per_layer[1],
              per_layer[2], per_layer[3], per_layer[4], dummy_volume, annulus);
  for (int k = 1; k <= 4; ++k) EXPECT_EQ(per_layer[static_cast<std::size_t>(k)], 31u) << "layer " << k;
  EXPECT_NEAR(dummy_volume / annulus, 1.0, 3e-3);
}

// The inlet's flux, sum over its particles of u ds (the trapezoid rule closed
// by the wall corners, u = 0): a uniform profile loses u ds / 2 at each corner,
// 2 % of the flow at 49 inlet particles; the "exact" rule (default) scales u
// to the profile's integral. A parabola vanishing at the walls: the trapezoid
// rule is low by (ds/H)^2 exactly, so the scale is 1 / (1 - 1/n^2).
TEST(ChannelInlet, ParticlesCarryTheProfilesFlux) {
  const auto inflow = [](const ParticleSet& p) {
    double q = 0;
    for (std::size_t a = 0; a < p.size(); ++a)
      if (p.kind[a] == ParticleKind::inlet) q += p.prescribed_u[a] * p.normal_x[a] * p.ds[a];
    return q;
  };
  ChannelGeometry g = cylinder_channel();
  EXPECT_NEAR(inflow(make_channel(g)), 0.2 * 0.5, 1e-14);
  g.left.inlet_flux = InletFlux::nodal;
  EXPECT_NEAR(inflow(make_channel(g)), 0.2 * (0.5 - g.dx), 1e-14);
  const double H = 0.5, U = 0.2;
  g.left.inlet_u = [=](double y) { return 6 * U * y * (H - y) / (H * H); };
  const ParticleSet nodal = make_channel(g);
  EXPECT_NEAR(inflow(nodal), U * H * (1 - 1.0 / 2500), 1e-14);
  g.left.inlet_flux = InletFlux::exact;
  const ParticleSet exact = make_channel(g);
  EXPECT_NEAR(inflow(exact), U * H, 1e-14);
  for (std::size_t a = 0; a < exact.size(); ++a) {
    if (exact.kind[a] == ParticleKind::inlet) {
      EXPECT_NEAR(exact.prescribed_u[a], nodal.prescribed_u[a] / (1 - 1.0 / 2500), 1e-14);
    }
  }
}

// ---------------------------------------------------------------------------
// Periodic Couette plates.

TEST(ChannelCouette, PeriodicPlates) {
  ChannelGeometry g;
  g.dx = 0.1 / 30;
  g.x_min = 0;
  g.x_max = 0.6;
  g.lower.shape.y_of_x = constant(0.0);
  g.upper.shape.y_of_x = constant(0.1);
  g.upper.u = 0.001;
  g.left.kind = g.right.kind = EndKind::periodic;
  ParticleSet p = make_channel(g);
  print_counts(p, "couette dx = 0.1/30");
  // couette dx = 0.1/30: 7020 particles: fluid 5220, boundary 360, inlet 0, outlet 0, dummy 1440
  EXPECT_EQ(p.count(ParticleKind::fluid), 180u * 29u);
  EXPECT_EQ(p.count(ParticleKind::boundary), 360u);
  EXPECT_EQ(p.count(ParticleKind::dummy), 1440u);
  EXPECT_EQ(p.size(), 180u * 29u + 360u + 1440u);
  EXPECT_DOUBLE_EQ(p.period_x, 0.6);
  EXPECT_EQ(p.x_origin, 0.0);
  expect_links(p);
  EXPECT_EQ(p.group_names.size(), 2u);
  const int upper = p.group_index("upper");
  for (std::size_t a = 0; a < p.size(); ++a) {
    EXPECT_GE(p.x[a], 0.0);
    EXPECT_LT(p.x[a], 0.6 - 1e-12);
    // On the lattice (1e-12 m: a few ulp of i dx).
    EXPECT_NEAR(p.x[a], std::round(p.x[a] / g.dx) * g.dx, 1e-12);
    EXPECT_NEAR(p.y[a], std::round(p.y[a] / g.dx) * g.dx, 1e-12);
    EXPECT_NEAR(p.volume[a], g.dx * g.dx, 1e-18);
    if (p.kind[a] == ParticleKind::boundary) {
      EXPECT_EQ(p.prescribed_u[a], p.group[a] == upper ? 0.001 : 0.0);
      EXPECT_NEAR(p.ds[a], g.dx, 1e-15);
    }
  }
}

// ---------------------------------------------------------------------------
// A backward-facing step: the lower wall a polyline with a vertical segment.

TEST(ChannelStep, OuterEdgeWithoutDuplicatesInnerCornerFilled) {
  ChannelGeometry g;
  g.dx = 0.1;
  g.x_min = 0;
  g.x_max = 6;
  g.lower.shape.points = {{0, 0.5}, {1, 0.5}, {1, 0}, {6, 0}};
  g.upper.shape.y_of_x = constant(1.0);
  g.left.kind = EndKind::inlet;
  g.left.inlet_u = constant(1.0);
  g.right.kind = EndKind::outlet;
  ParticleSet p = make_channel(g);
  print_counts(p, "step dx = 0.1");
  // step dx = 0.1: 1261 particles: fluid 481, boundary 127, inlet 4, outlet 9, dummy 640
  expect_links(p);
  const double dx = g.dx;
  const auto lower = [](double x) { return x <= 1 ? 0.5 : 0.0; };
  // No two particles closer than 0.5 dx (so no duplicates anywhere).
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b)
      ASSERT_GE(std::hypot(p.x[a] - p.x[b], p.y[a] - p.y[b]), 0.5 * dx)
          << to_string(p.kind[a]) << " (" << p.x[a] << ", " << p.y[a] << "), " << to_string(p.kind[b]);
  // Every particle on the lattice (walls and ends are axis-aligned with lattice endpoints).
  std::map<std::pair<long, long>, std::size_t> at;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const long i = std::lround(p.x[a] / dx), j = std::lround(p.y[a] / dx);
    EXPECT_NEAR(p.x[a], static_cast<double>(i) * dx, 1e-12);
    EXPECT_NEAR(p.y[a], static_cast<double>(j) * dx, 1e-12);
    at[{i, j}] = a;
    if (p.kind[a] == ParticleKind::dummy) {
      const bool in_fluid = p.x[a] > 1e-12 && p.x[a] < 6 - 1e-12 && p.y[a] > lower(p.x[a]) + 1e-12 && p.y[a] < 1 - 1e-12;
      EXPECT_FALSE(in_fluid) << "dummy at (" << p.x[a] << ", " << p.y[a] << ")";
    }
    if (p.kind[a] == ParticleKind::fluid) {
      const double d = std::min({p.y[a] - lower(p.x[a]), 1 - p.y[a], p.x[a] <= 1 ? 1e300 : std::hypot(p.x[a] - 1, std::max(0.0, p.y[a] - 0.5))});
      EXPECT_GE(d, 0.5 * dx - 1e-12);
    }
  }
  // Under the outer edge (1, 0.5): the four layers below the upper step face
  // and left of the vertical face meet in a 4 x 4 block, each node once.
  for (long i = 6; i <= 9; ++i)
    for (long j = 1; j <= 4; ++j) {
      ASSERT_TRUE(at.count({i, j})) << "(" << i << ", " << j << ")";
      EXPECT_EQ(p.kind[at[std::make_pair(i, j)]], ParticleKind::dummy);
    }
  // The outer edge itself is a wall particle with the diagonal normal.
  ASSERT_TRUE(at.count({10, 5}));
  const std::size_t edge = at[{10, 5}];
  EXPECT_EQ(p.kind[edge], ParticleKind::boundary);
  EXPECT_NEAR(p.normal_x[edge], std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(p.normal_y[edge], std::sqrt(0.5), 1e-15);
  // The inner corner (1, 0): its quadrant x < 1, y < 0 is filled, linked to it.
  ASSERT_TRUE(at.count({10, 0}));
  const std::size_t inner = at[{10, 0}];
  EXPECT_EQ(p.kind[inner], ParticleKind::boundary);
  for (long i = 0; i <= 4; ++i)
    for (long j = 0; j <= 4; ++j) {
      if (i == 0 && j == 0) continue;
      ASSERT_TRUE(at.count({10 - i, -j})) << "(" << 10 - i << ", " << -j << ")";
      const std::size_t d = at[{10 - i, -j}];
      EXPECT_EQ(p.kind[d], ParticleKind::dummy);
      if (j > 0) {
        EXPECT_EQ(p.link[d], static_cast<int>(inner)) << "(" << 10 - i << ", " << -j << ")";
      }
    }
}

// ---------------------------------------------------------------------------
// Impossible input.

template <typename F>
std::string error_of(F&& make) {
  try {
    make();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ChannelErrors, ImpossibleInputIsRejected) {
  ChannelGeometry g = cylinder_channel();
  g.bodies.clear();
  g.left.kind = g.right.kind = EndKind::periodic;
  g.x_max = 0.615;
  g.upper.shape.y_of_x = constant(0.1);
  EXPECT_EQ(error_of([&] { make_channel(g); }), "geometry: periodic channel length 0.615 is not a multiple of dx = 0.01");
  g.x_max = 0.61;  // 61 dx (0.61 / 0.01 = 61 + 7e-15): accepted
  EXPECT_NO_THROW(make_channel(g));
  g.x_max = 0.6;
  EXPECT_NO_THROW(make_channel(g));
  g.right.kind = EndKind::outlet;
  EXPECT_EQ(error_of([&] { make_channel(g); }), "geometry: the left end is periodic but the right end is not");

  ChannelGeometry body = cylinder_channel();
  body.bodies[0].y = 0.04;  // r = 0.05: reaches below y = 0
  EXPECT_EQ(error_of([&] { make_channel(body); }), "geometry: body 'cylinder' overlaps the lower wall");
  body.bodies[0].y = 0.47;
  EXPECT_EQ(error_of([&] { make_channel(body); }), "geometry: body 'cylinder' overlaps the upper wall");
  body.bodies[0].y = 0.25;
  body.bodies[0].x = 0.03;
  EXPECT_EQ(error_of([&] { make_channel(body); }), "geometry: body 'cylinder' overlaps the left end");
  EXPECT_THROW(make_channel(body), std::runtime_error);

  // A fin two spacings thick: the dummies of one face fall in the fluid beyond the other.
  ChannelGeometry fin = cylinder_channel();
  fin.bodies.clear();
  fin.lower.shape = {};
  fin.lower.shape.points = {{0, 0}, {0.5, 0}, {0.5, 0.3}, {0.52, 0.3}, {0.52, 0}, {1, 0}};
  const std::string message = error_of([&] { make_channel(fin); });
  EXPECT_EQ(message.rfind("geometry: a dummy of the 'lower' boundary", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);

  ChannelGeometry flipped = cylinder_channel();
  flipped.upper.shape.y_of_x = constant(-0.1);
  EXPECT_THROW(make_channel(flipped), GeometryError);
}

}  // namespace
}  // namespace eisph
