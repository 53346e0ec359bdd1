// Tests of the channel particle generator (geometry/channel.hpp): the cavity
// reproduced on top of it, the duct's curved wall, a cylinder in a channel,
// periodic Couette plates, a backward-facing step, and impossible input.
#include "geometry/channel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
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

}  // namespace
}  // namespace eisph
