// Tests of the quartic kernel (normalisation in 1, 2 and 3 dimensions,
// support, smoothness, derivative, lattice sums in 2-D and 3-D) and of the
// cell-list neighbour search against a brute-force O(N^2) search on the
// cavity lattice and on jittered 3-D blocks.
#include "kernel/quartic_kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <set>
#include <tuple>
#include <vector>

#include "geometry/cavity.hpp"
#include "neighbours/neighbour_pairs.hpp"

namespace eisph {
namespace {

constexpr double pi = std::numbers::pi;

double alpha_of(double h) { return 96.0 / (1199.0 * pi * h * h); }

// The integral of W over R^d, d = k.dimension(): int_0^{2.5h} S_d(r) W(r) dr
// with the measure of the sphere S_1 = 2, S_2 = 2 pi r, S_3 = 4 pi r^2, by
// 5-point Gauss-Legendre on sub-intervals of the three polynomial pieces;
// S_d W is a polynomial of degree at most 6 on each piece, so the rule (exact
// to degree 9) is exact and only round-off remains.
double kernel_integral(const QuarticKernel& k) {
  constexpr std::array<double, 5> node = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                          0.9061798459386640};
  constexpr std::array<double, 5> weight = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                            0.2369268850561891, 0.2369268850561891};
  const double h = k.h();
  const std::array<double, 4> breaks = {0.0, 0.5 * h, 1.5 * h, 2.5 * h};
  double sum = 0;
  for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
    constexpr int sub = 4;
    const double width = (breaks[p + 1] - breaks[p]) / sub;
    for (int s = 0; s < sub; ++s) {
      const double mid = breaks[p] + (s + 0.5) * width;
      for (std::size_t g = 0; g < node.size(); ++g) {
        const double r = mid + 0.5 * width * node[g];
        const double sphere = k.dimension() == 1 ? 2.0 : k.dimension() == 2 ? 2.0 * pi * r : 4.0 * pi * r * r;
        sum += 0.5 * width * weight[g] * sphere * k.value(r);
      }
    }
  }
  return sum;
}

TEST(KernelNormalisation, IntegralOverThePlaneIsOne) {
  for (const double h : {1.0, 0.02, 1.2 / 60}) {
    const QuarticKernel k(h);
    // Exact quadrature of a piecewise polynomial: round-off only (~20 terms of size 1e-1).
    EXPECT_NEAR(kernel_integral(k), 1.0, 1e-12) << "h = " << h;
  }
}

TEST(KernelNormalisation, IntegralOverTheLineAndSpaceIsOne) {
  for (const int dimension : {1, 3})
    for (const double h : {1.0, 0.02, 1.2 / 60}) {
      const QuarticKernel k(h, dimension);
      EXPECT_EQ(k.dimension(), dimension);
      EXPECT_NEAR(kernel_integral(k), 1.0, 1e-12) << "d = " << dimension << ", h = " << h;
    }
  EXPECT_EQ(QuarticKernel(1.0).dimension(), 2);
  // The value at 0 in 3-D: w(0) / (20 pi h^3) (w(0) = 14.375, next test).
  EXPECT_NEAR(QuarticKernel(0.5, 3).value(0.0), 14.375 / (20 * pi * 0.125), 1e-15 * 14.375 / (20 * pi * 0.125));
  EXPECT_THROW(QuarticKernel(1.0, 0), std::invalid_argument);
  EXPECT_THROW(QuarticKernel(1.0, 4), std::invalid_argument);
}

// In 3-D on the cubic lattice (i, j, k) dx, V = dx^3, h = 1.2 dx as in 2-D:
// the zeroth moment sum_b V W_ab and the first moment -sum_b V x_ab grad_a W_ab
// (diagonal; the off-diagonal entries cancel by symmetry).
TEST(KernelLatticeSums, ThreeDimensionalMomentsAreNearlyOneAndIdentity) {
  const double dx = 1.0 / 40;
  for (const double f : {1.2, 2.0}) {
    const QuarticKernel k(f * dx, 3);
    const double V = dx * dx * dx;
    const int reach = static_cast<int>(std::ceil(QuarticKernel::support_factor * f)) + 1;
    double s = 0, mxx = 0, mzz = 0, mxy = 0;
    for (int l = -reach; l <= reach; ++l)
      for (int j = -reach; j <= reach; ++j)
        for (int i = -reach; i <= reach; ++i) {
          const double rx = -i * dx, ry = -j * dx, rz = -l * dx;
          const double r = std::sqrt(rx * rx + ry * ry + rz * rz);
          s += V * k.value(r);
          if (r == 0) continue;
          const double g = k.derivative(r) / r;  // grad_a W_ab = g x_ab
          mxx -= V * rx * g * rx;
          mzz -= V * rz * g * rz;
          mxy -= V * rx * g * ry;
        }
    // Lattice-sum (aliasing) errors, measured S - 1 = 1.79e-5 and M - 1 =
    // 4.26e-3 at h/dx = 1.2, 4.5e-6 and -1.08e-4 at 2: bounds with a margin of
    // about 2 (a wrong alpha_3, even by a factor 1 + 1e-3, fails the S bound).
    const double s_tol = f < 1.5 ? 4e-5 : 1e-5, m_tol = f < 1.5 ? 8e-3 : 2.5e-4;
    EXPECT_NEAR(s, 1.0, s_tol) << "h/dx = " << f;
    EXPECT_NEAR(mxx, 1.0, m_tol) << "h/dx = " << f;
    EXPECT_NEAR(mzz, mxx, 1e-13) << "h/dx = " << f;  // the cube's symmetry: round-off only
    EXPECT_NEAR(mxy, 0.0, 1e-13) << "h/dx = " << f;
  }
}

TEST(KernelNormalisation, ValueAtZero) {
  // w(0) = 2.5^4 - 5 1.5^4 + 10 0.5^4 = 39.0625 - 25.3125 + 0.625 = 14.375 (exact in binary).
  constexpr double w0 = 2.5 * 2.5 * 2.5 * 2.5 - 5 * 1.5 * 1.5 * 1.5 * 1.5 + 10 * 0.5 * 0.5 * 0.5 * 0.5;
  static_assert(w0 == 14.375);
  for (const double h : {1.0, 0.02, 0.37}) {
    const QuarticKernel k(h);
    const double expected = 96.0 / (1199.0 * pi * h * h) * w0;
    // Round-off: a few ulps of the product.
    EXPECT_NEAR(k.value(0.0), expected, 4e-16 * expected) << "h = " << h;
    EXPECT_DOUBLE_EQ(k.support_radius(), 2.5 * h);
    EXPECT_DOUBLE_EQ(k.h(), h);
  }
}

TEST(KernelNormalisation, RejectsNonPositiveH) {
  EXPECT_THROW(QuarticKernel(0.0), std::invalid_argument);
  EXPECT_THROW(QuarticKernel(-1.0), std::invalid_argument);
  EXPECT_THROW(QuarticKernel(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(KernelSupport, ZeroOutsideTwoAndAHalfH) {
  const double h = 0.02;
  const QuarticKernel k(h);
  const double rs = k.support_radius();
  for (const double r : {rs, std::nextafter(rs, 1.0), rs * (1 + 1e-12), 3 * h, 10 * h, 1e6 * h}) {
    // Exactly zero: the q >= 2.5 branch returns 0.
    EXPECT_EQ(k.value(r), 0.0) << "r/h = " << r / h;
    EXPECT_EQ(k.derivative(r), 0.0) << "r/h = " << r / h;
  }
  // Inside the support W > 0 and dW/dr <= 0 (header: "dW/dr (<= 0)").
  for (int i = 0; i < 250; ++i) {
    const double r = (i + 0.5) * 0.01 * h;
    EXPECT_GT(k.value(r), 0.0) << "r/h = " << r / h;
    EXPECT_LE(k.derivative(r), 0.0) << "r/h = " << r / h;
  }
  // dW/dr(0) = alpha (-4 2.5^3 + 20 1.5^3 - 40 0.5^3) / h = 0 exactly (W is smooth at r = 0).
  EXPECT_EQ(k.derivative(0.0), 0.0);
}

TEST(KernelSmoothness, ContinuousValueAndDerivativeAtTheKnots) {
  // h a power of two, so q = r/h is exact and the two neighbouring doubles of
  // the knot fall on the two different polynomial pieces.
  for (const double h : {1.0, 0.25}) {
    const QuarticKernel k(h);
    const double alpha = alpha_of(h);
    for (const double qb : {0.5, 1.5, 2.5}) {
      const double rb = qb * h;
      const double below = std::nextafter(rb, 0.0), above = std::nextafter(rb, 10.0);
      ASSERT_LT(below / h, qb);
      ASSERT_GE(above / h, qb);
      // A jump would be O(alpha); here only round-off of w (terms <= 40, ~1e-14)
      // and W' times one ulp of r remain.
      EXPECT_NEAR(k.value(below), k.value(above), 1e-13 * alpha) << "q = " << qb;
      EXPECT_NEAR(k.value(below), k.value(rb), 1e-13 * alpha) << "q = " << qb;
      EXPECT_NEAR(k.derivative(below), k.derivative(above), 1e-13 * alpha / h) << "q = " << qb;
      EXPECT_NEAR(k.derivative(below), k.derivative(rb), 1e-13 * alpha / h) << "q = " << qb;
    }
    // At the outer knot both one-sided limits are zero.
    EXPECT_NEAR(k.value(std::nextafter(2.5 * h, 0.0)), 0.0, 1e-13 * alpha);
    EXPECT_NEAR(k.derivative(std::nextafter(2.5 * h, 0.0)), 0.0, 1e-13 * alpha / h);
  }
}

TEST(KernelDerivative, MatchesCentralFiniteDifference) {
  const double h = 0.02;
  const QuarticKernel k(h);
  const double alpha = alpha_of(h);
  const double eps = 1e-5 * h;
  // Truncation eps^2/6 sup|W'''| = eps^2/6 * 72 alpha/h^3 = 1.2e-9 alpha/h (sup|w'''| = 72 at q = 0.5);
  // round-off 1e-14 alpha / (2 eps) = 5e-10 alpha/h. Tolerance 5e-9 alpha/h (|W'| reaches ~12 alpha/h).
  const double tol = 5e-9 * alpha / h;
  for (int i = 1; i <= 270; ++i) {
    const double r = i * 0.01 * h;
    const double fd = (k.value(r + eps) - k.value(r - eps)) / (2 * eps);
    EXPECT_NEAR(k.derivative(r), fd, tol) << "r/h = " << r / h;
  }
}

// Lattice sums at a node of the infinite lattice (i dx, j dx), V = dx^2:
//   S = sum_b V W_ab (b = a included),  G = sum_b V grad_a W_ab,
//   M = -sum_b V x_ab (x) grad_a W_ab.
struct LatticeSums {
  double s = 0;
  std::array<double, 2> g{};
  std::array<std::array<double, 2>, 2> m{};
  double grad_scale = 0;  // sum |V grad W|, for round-off tolerances
};

LatticeSums lattice_sums(double dx, double h_over_dx) {
  const QuarticKernel k(h_over_dx * dx);
  const double V = dx * dx;
  const int reach = static_cast<int>(std::ceil(QuarticKernel::support_factor * h_over_dx)) + 1;
  LatticeSums out;
  for (int j = -reach; j <= reach; ++j) {
    for (int i = -reach; i <= reach; ++i) {
      // x_ab = x_a - x_b with a at the origin.
      const double rx = -i * dx, ry = -j * dx;
      const double r = std::hypot(rx, ry);
      out.s += V * k.value(r);
      if (r == 0) continue;
      const std::array<double, 2> x = {rx, ry};
      const std::array<double, 2> g = {k.derivative(r) * rx / r, k.derivative(r) * ry / r};
      for (std::size_t c = 0; c < 2; ++c) {
        out.g[c] += V * g[c];
        out.grad_scale += V * std::abs(g[c]);
        for (std::size_t d = 0; d < 2; ++d) out.m[c][d] -= V * x[c] * g[d];
      }
    }
  }
  return out;
}

TEST(KernelLatticeSums, ZerothMomentIsNearlyOne) {
  const double dx = 1.0 / 60;
  // Lattice-sum (aliasing) error of the quartic, measured 2.96e-4 at h/dx = 1.2
  // and 4.4e-6 at h/dx = 2; bounds with a margin of ~1.7x / ~2.3x.
  EXPECT_NEAR(lattice_sums(dx, 1.2).s, 1.0, 5e-4);
  EXPECT_NEAR(lattice_sums(dx, 2.0).s, 1.0, 1e-5);
}

TEST(KernelLatticeSums, GradientSumVanishesBySymmetry) {
  const double dx = 1.0 / 60;
  for (const double f : {1.0, 1.2, 1.5, 2.0}) {
    const LatticeSums s = lattice_sums(dx, f);
    // Terms of b and its mirror image cancel exactly; round-off of the sum only.
    EXPECT_NEAR(s.g[0], 0.0, 1e-12 * s.grad_scale) << "h/dx = " << f;
    EXPECT_NEAR(s.g[1], 0.0, 1e-12 * s.grad_scale) << "h/dx = " << f;
    EXPECT_GT(s.grad_scale, 1.0 / (f * dx));  // the sums are not trivially empty
  }
}

TEST(KernelLatticeSums, FirstMomentIsNearlyIdentity) {
  const double dx = 1.0 / 60;
  for (const auto& [f, tol] : {std::pair{1.2, 4e-3}, std::pair{2.0, 1e-4}}) {
    const LatticeSums s = lattice_sums(dx, f);
    // Off-diagonal: zero by reflection symmetry (round-off, terms O(1)).
    EXPECT_NEAR(s.m[0][1], 0.0, 1e-13) << "h/dx = " << f;
    EXPECT_NEAR(s.m[1][0], 0.0, 1e-13) << "h/dx = " << f;
    // xx and yy: equal by the 90-degree symmetry of the lattice (round-off).
    EXPECT_NEAR(s.m[0][0], s.m[1][1], 1e-13) << "h/dx = " << f;
    // Diagonal: lattice-sum error, measured +2.49e-3 (h/dx = 1.2) and -5.3e-5 (h/dx = 2);
    // tolerances 4e-3 and 1e-4 (~1.6x / ~1.9x margin).
    EXPECT_NEAR(s.m[0][0], 1.0, tol) << "h/dx = " << f;
  }
}

// ---------------------------------------------------------------------------
// Neighbour pairs

struct CavityPairs {
  ParticleSet particles;
  QuarticKernel kernel;
  NeighbourPairs pairs;
};

CavityPairs cavity_pairs(int n, double h_over_dx) {
  CavityGeometry g;
  g.n = n;
  ParticleSet p = make_cavity(g);
  const QuarticKernel k(h_over_dx * p.dx);
  NeighbourPairs pairs = find_neighbour_pairs(p, k);
  return {std::move(p), k, std::move(pairs)};
}

// Same criterion as the search, evaluated in the same floating-point way.
bool within_support(const ParticleSet& p, const QuarticKernel& k, std::size_t a, std::size_t b) {
  const double rx = p.x[a] - p.x[b], ry = p.y[a] - p.y[b];
  const double radius = k.support_radius();
  return rx * rx + ry * ry < radius * radius;
}

TEST(NeighbourPairs, PairsAreInsideTheSupportAndNotSelf) {
  const auto [p, k, pairs] = cavity_pairs(12, 1.2);
  ASSERT_EQ(pairs.rows(), p.size());
  ASSERT_EQ(pairs.offset.front(), 0u);
  ASSERT_EQ(pairs.offset.back(), pairs.size());
  for (std::size_t a = 0; a < p.size(); ++a) {
    ASSERT_LE(pairs.offset[a], pairs.offset[a + 1]);
    for (std::size_t e = pairs.offset[a]; e < pairs.offset[a + 1]; ++e) {
      EXPECT_NE(static_cast<std::size_t>(pairs.neighbour[e]), a);
      EXPECT_LT(pairs.r[e], k.support_radius());
    }
  }
}

TEST(NeighbourPairs, SameSetsAsBruteForceSearch) {
  for (const double f : {1.0, 1.2, 1.5, 2.0}) {
    const auto [p, k, pairs] = cavity_pairs(12, f);
    std::size_t total = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
      std::set<int> brute;
      for (std::size_t b = 0; b < p.size(); ++b)
        if (b != a && within_support(p, k, a, b)) brute.insert(static_cast<int>(b));
      const std::set<int> found(pairs.neighbour.begin() + static_cast<std::ptrdiff_t>(pairs.offset[a]),
                                pairs.neighbour.begin() + static_cast<std::ptrdiff_t>(pairs.offset[a + 1]));
      EXPECT_EQ(found.size(), pairs.offset[a + 1] - pairs.offset[a]) << "duplicates at a = " << a;
      EXPECT_EQ(found, brute) << "h/dx = " << f << ", a = " << a << " at (" << p.x[a] << ", " << p.y[a] << ")";
      total += brute.size();
    }
    EXPECT_EQ(pairs.size(), total) << "h/dx = " << f;
  }
}

// Lattice pairs at a distance of exactly 2.5 h (here 3 dx, h = 1.2 dx) sit on
// the edge of the support: r^2 < (2.5 h)^2 decides them by round-off, but the
// decision must be the one the brute-force search makes. For N = 33 the pairs
// between columns i = 14 and 17 (and rows j = 14 and 17) have r = 2.5 h (1 - 3.3e-16)
// and are missed by the cell list: floor((x - x0) / 2.5h) puts them two cells
// apart (5.999... rounds down, 7 stays 7), outside the 3x3 cells searched.
// 168 of 41700 pairs are missed. Also N = 61, 63 at h = 1.2 dx, and other N at
// h = 1.6 dx and 2 dx. Harmless numerically (W ~ 1e-60 alpha there) but it
// breaks the documented contract "all b != a with r_ab < 2.5 h".
TEST(NeighbourPairs, SameSetsAsBruteForceAtTheSupportEdge) {
  const auto [p, k, pairs] = cavity_pairs(33, 1.2);
  std::size_t missed = 0, total = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const std::set<int> found(pairs.neighbour.begin() + static_cast<std::ptrdiff_t>(pairs.offset[a]),
                              pairs.neighbour.begin() + static_cast<std::ptrdiff_t>(pairs.offset[a + 1]));
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (b == a || !within_support(p, k, a, b)) continue;
      ++total;
      if (!found.count(static_cast<int>(b))) {
        ++missed;
        if (missed <= 4)
          ADD_FAILURE() << "pair missed: a at (" << std::lround(p.x[a] / p.dx) << ", " << std::lround(p.y[a] / p.dx)
                        << "), b at (" << std::lround(p.x[b] / p.dx) << ", " << std::lround(p.y[b] / p.dx)
                        << "), r/(2.5h) - 1 = " << std::hypot(p.x[a] - p.x[b], p.y[a] - p.y[b]) / k.support_radius() - 1;
      }
    }
  }
  EXPECT_EQ(missed, 0u) << "of " << total << " pairs";
  EXPECT_EQ(pairs.size(), total);
}

TEST(NeighbourPairs, InteriorStencil) {
  // At h = 1.2 dx the (open) support 3 dx holds the 24 lattice offsets with
  // i^2 + j^2 < 9. The 4 offsets at exactly 3 dx = 2.5 h are in or out by
  // round-off of r^2 < (2.5 h)^2, harmlessly: W and dW/dr are ~0 there.
  const auto [p, k, pairs] = cavity_pairs(12, 1.2);
  const double dx = p.dx, alpha = alpha_of(k.h());
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != ParticleKind::fluid) continue;
    std::set<std::pair<long, long>> offsets;
    for (std::size_t e = pairs.offset[a]; e < pairs.offset[a + 1]; ++e) {
      const long i = std::lround(pairs.rx[e] / dx), j = std::lround(pairs.ry[e] / dx);
      offsets.insert({i, j});
      EXPECT_LE(i * i + j * j, 9) << "a = " << a;
      if (i * i + j * j == 9) {
        // (2.5 - q)^4 with |2.5 - q| ~ 1e-15: W ~ 1e-60 alpha.
        EXPECT_LT(pairs.w[e], 1e-40 * alpha);
        EXPECT_LT(std::abs(pairs.gx[e]) + std::abs(pairs.gy[e]), 1e-40 * alpha / k.h());
      }
    }
    for (long j = -2; j <= 2; ++j)
      for (long i = -2; i <= 2; ++i)
        if ((i != 0 || j != 0) && i * i + j * j < 9) {
          EXPECT_TRUE(offsets.count({i, j})) << "a = " << a << " misses (" << i << ", " << j << ")";
        }
  }
}

TEST(NeighbourPairs, ListsAreSymmetric) {
  const auto [p, k, pairs] = cavity_pairs(12, 1.2);
  std::set<std::pair<int, int>> all;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t e = pairs.offset[a]; e < pairs.offset[a + 1]; ++e)
      all.insert({static_cast<int>(a), pairs.neighbour[e]});
  for (const auto& [a, b] : all) EXPECT_TRUE(all.count({b, a})) << a << " -> " << b << " but not back";
}

TEST(NeighbourPairs, GeometryAndKernelGradientAreConsistent) {
  const auto [p, k, pairs] = cavity_pairs(12, 1.2);
  const double alpha = alpha_of(k.h());
  for (std::size_t a = 0; a < p.size(); ++a) {
    for (std::size_t e = pairs.offset[a]; e < pairs.offset[a + 1]; ++e) {
      const auto b = static_cast<std::size_t>(pairs.neighbour[e]);
      // x_ab = x_a - x_b: the same subtraction, bitwise equal.
      EXPECT_EQ(pairs.rx[e], p.x[a] - p.x[b]);
      EXPECT_EQ(pairs.ry[e], p.y[a] - p.y[b]);
      // Round-off: one ulp of sqrt/hypot.
      EXPECT_NEAR(pairs.r[e], std::hypot(pairs.rx[e], pairs.ry[e]), 4e-16 * pairs.r[e]);
      const double dwdr = k.derivative(pairs.r[e]);
      // grad_a W_ab = dW/dr x_ab / r: round-off (|dW/dr| <= ~12 alpha/h).
      EXPECT_NEAR(pairs.gx[e], dwdr * pairs.rx[e] / pairs.r[e], 1e-14 * alpha / k.h());
      EXPECT_NEAR(pairs.gy[e], dwdr * pairs.ry[e] / pairs.r[e], 1e-14 * alpha / k.h());
      EXPECT_NEAR(pairs.w[e], k.value(pairs.r[e]), 1e-14 * alpha);
      // dW/dr <= 0, so grad_a W_ab . x_ab = r dW/dr <= 0.
      EXPECT_LE(pairs.gx[e] * pairs.rx[e] + pairs.gy[e] * pairs.ry[e], 0.0);
    }
  }
}

// Three dimensions: a jittered 7 x 6 x 5 block of points, uniform or with a
// spacing that varies (h_ab = (h_a + h_b)/2), and periodic in x; every pair
// set equal to a brute-force search with the same criterion, the z parts
// consistent, and W with the 3-D normalisation.
ParticleSet jittered_block(bool graded, bool periodic) {
  ParticleSet p;
  p.dx = 0.1;
  unsigned seed = 12345;
  const auto jitter = [&] {  // in [-0.2, 0.2) dx, reproducible
    seed = seed * 1103515245u + 12345u;
    return 0.1 * (0.4 * static_cast<double>((seed >> 8) & 0xffff) / 65536.0 - 0.2);
  };
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 7; ++i) {
        p.add((i + 0.5) * 0.1 + jitter(), (j + 0.5) * 0.1 + jitter(), 1e-3, ParticleKind::fluid);
        p.z.push_back((k + 0.5) * 0.1 + jitter());
        if (graded) p.spacing.push_back(0.1 * (1.0 + 0.1 * i));
      }
  if (periodic) {
    p.period_x = 0.7;  // the cell list needs three supports in a period: 3 x 2.5 x 0.9 x 0.1 = 0.675 m at h/dx = 0.9
    p.x_origin = 0.0;
  }
  return p;
}

TEST(NeighbourPairs, ThreeDimensionalSetsAsBruteForceSearch) {
  for (const auto& [graded, periodic, h_over_dx] : {std::tuple{false, false, 1.2}, std::tuple{true, false, 1.2},
                                                   std::tuple{false, true, 0.9}}) {
    const ParticleSet p = jittered_block(graded, periodic);
    ASSERT_EQ(p.dimension(), 3);
    const NeighbourPairs pairs = find_neighbour_pairs(p, h_over_dx);
    ASSERT_EQ(pairs.rz.size(), pairs.size());
    ASSERT_EQ(pairs.gz.size(), pairs.size());
    std::size_t total = 0;
    for (std::size_t a = 0; a < p.size(); ++a) {
      std::set<int> brute;
      for (std::size_t b = 0; b < p.size(); ++b) {
        const double rx = p.separation_x(p.x[a], p.x[b]), ry = p.y[a] - p.y[b], rz = p.z[a] - p.z[b];
        const double support = QuarticKernel::support_factor * 0.5 *
                               (smoothing_length(p, a, h_over_dx) + smoothing_length(p, b, h_over_dx));
        if (b != a && !(rx * rx + ry * ry + rz * rz >= support * support)) brute.insert(static_cast<int>(b));
      }
      const std::set<int> found(pairs.neighbour.begin() + static_cast<std::ptrdiff_t>(pairs.offset[a]),
                                pairs.neighbour.begin() + static_cast<std::ptrdiff_t>(pairs.offset[a + 1]));
      EXPECT_EQ(found.size(), pairs.offset[a + 1] - pairs.offset[a]) << "duplicates at a = " << a;
      EXPECT_EQ(found, brute) << "graded " << graded << ", periodic " << periodic << ", a = " << a;
      total += brute.size();
      for (std::size_t e = pairs.offset[a]; e < pairs.offset[a + 1]; ++e) {
        const auto b = static_cast<std::size_t>(pairs.neighbour[e]);
        EXPECT_EQ(pairs.rz[e], p.z[a] - p.z[b]);  // the same subtraction, bitwise
        EXPECT_NEAR(pairs.r[e], std::sqrt(pairs.rx[e] * pairs.rx[e] + pairs.ry[e] * pairs.ry[e] + pairs.rz[e] * pairs.rz[e]),
                    4e-16 * pairs.r[e]);
        const QuarticKernel k(pairs.h[e], 3);
        const double scale = k.value(0.0);  // alpha_3 w(0), the largest |W|
        EXPECT_NEAR(pairs.w[e], k.value(pairs.r[e]), 1e-14 * scale);
        const double dwdr_over_r = k.derivative(pairs.r[e]) / pairs.r[e];
        EXPECT_NEAR(pairs.gz[e], dwdr_over_r * pairs.rz[e], 1e-13 * scale / k.h());
        EXPECT_NEAR(pairs.gx[e], dwdr_over_r * pairs.rx[e], 1e-13 * scale / k.h());
      }
    }
    EXPECT_EQ(pairs.size(), total);
    EXPECT_GT(total, 10 * p.size());  // not trivially empty: about 50 neighbours a particle inside
  }
}

TEST(NeighbourPairs, KernelAndSetMustShareTheirDimension) {
  ParticleSet p = jittered_block(false, false);
  EXPECT_THROW(find_neighbour_pairs(p, QuarticKernel(0.12)), std::invalid_argument);   // 2-D kernel, 3-D set
  EXPECT_EQ(find_neighbour_pairs(p, QuarticKernel(0.12, 3)).size(), find_neighbour_pairs(p, 1.2).size());
  p.z.pop_back();  // a z for every particle, or none
  EXPECT_THROW(find_neighbour_pairs(p, 1.2), std::invalid_argument);
}

TEST(NeighbourPairs, EmptyParticleSet) {
  const ParticleSet none;
  const NeighbourPairs pairs = find_neighbour_pairs(none, QuarticKernel(1.0));
  EXPECT_EQ(pairs.rows(), 0u);
  EXPECT_EQ(pairs.size(), 0u);
}

}  // namespace
}  // namespace eisph
