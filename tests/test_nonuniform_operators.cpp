// The operators on non-uniform distributions: the pair smoothing length
// h_ab = (h_a + h_b)/2, the volumes of eq. 23, V_a = 1/sum_b W_ab, and the
// kernel gradient correction; and the same operators built by rows (one MPI
// rank's block of the particles: OperatorRows, run serially and on 2 and 3
// ranks by CTest's MpiRanks<N>.PetscSolvers).
//
// The non-uniform set is a graded tensor lattice of [0, 1]^2: node i sits at
// x(xi_i), xi_i = (i + 1/2)/n, with x(xi) = xi - A sin(2 pi xi)/(2 pi), so the
// local spacing dx/dxi / n = (1 - A cos 2 pi xi)/n is smallest at the walls
// and largest in the middle (ratio (1 + A)/(1 - A) = 1.86 at A = 0.3) and
// changes smoothly. The cell of node i runs from x(i/n) to x((i+1)/n), so
// the cells tile [0, 1]^2 exactly; the lattice continues 4 nodes outward on
// every side (kind dummy: full kernel supports inside).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "case/case_config.hpp"
#include "kernel/quartic_kernel.hpp"
#include "linalg/petsc_session.hpp"
#include "linalg/row_split.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/momentum_exchange.hpp"
#include "operators/operator_set.hpp"
#include "operators/sph_operators.hpp"

namespace eisph {
namespace {

constexpr double h_over_dx = 1.2;

double graded(double xi, double amplitude) { return xi - amplitude * std::sin(2 * std::numbers::pi * xi) / (2 * std::numbers::pi); }

// Fluid on the cells inside [0,1]^2, dummies on 4 layers outside.
ParticleSet graded_lattice(int n, double amplitude) {
  ParticleSet p;
  std::vector<double> node, width;
  for (int i = -4; i < n + 4; ++i) {
    node.push_back(graded((i + 0.5) / n, amplitude));
    width.push_back(graded((i + 1.0) / n, amplitude) - graded(static_cast<double>(i) / n, amplitude));
  }
  double smallest = 1;
  for (std::size_t j = 0; j < node.size(); ++j) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      const bool inside = i >= 4 && j >= 4 && i < node.size() - 4 && j < node.size() - 4;
      p.add(node[i], node[j], width[i] * width[j], inside ? ParticleKind::fluid : ParticleKind::dummy);
      p.spacing.push_back(std::sqrt(width[i] * width[j]));
      smallest = std::min(smallest, p.spacing.back());
    }
  }
  p.dx = smallest;
  return p;
}

using Field = std::function<double(double, double)>;
Eigen::VectorXd sample(const ParticleSet& p, const Field& f) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(p.size()));
  for (std::size_t a = 0; a < p.size(); ++a) out[static_cast<Eigen::Index>(a)] = f(p.x[a], p.y[a]);
  return out;
}

// Fluid particles whose support lies inside the fluid (at least 3 local spacings from the walls).
std::vector<int> deep_interior(const ParticleSet& p) {
  std::vector<int> out;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const double margin = 3.0 * h_over_dx * p.spacing_of(a);
    if (p.kind[a] == ParticleKind::fluid && std::min({p.x[a], p.y[a], 1 - p.x[a], 1 - p.y[a]}) > margin)
      out.push_back(static_cast<int>(a));
  }
  return out;
}

TEST(KernelSumVolumes, EqualDxSquaredInALatticeInterior) {
  // Eq. 23 on a uniform lattice: V_a = 1/sum_b W_ab = dx^2 / (dx^2 sum_b W(r_b)),
  // and dx^2 sum over the lattice of W is the lattice quadrature of int W = 1,
  // exact up to the aliasing of the quartic kernel's Fourier transform at
  // h = 1.2 dx. Measured 1 - 3.0e-4 (printed); bound 1e-3.
  ParticleSet p;
  const int n = 20;
  p.dx = 1.0 / n;
  for (int j = -4; j <= n + 4; ++j)
    for (int i = -4; i <= n + 4; ++i) {
      const bool inside = i > 0 && j > 0 && i < n && j < n;
      p.add(i * p.dx, j * p.dx, p.dx * p.dx, inside ? ParticleKind::fluid : ParticleKind::dummy);
    }
  p.spacing.assign(p.size(), p.dx);  // non-uniform in form, uniform in fact
  const NeighbourPairs pairs = find_neighbour_pairs(p, h_over_dx);
  assign_kernel_sum_volumes(p, pairs, h_over_dx);
  double worst = 0, ratio_seen = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != ParticleKind::fluid) continue;
    const double ratio = p.volume[a] / (p.dx * p.dx);
    if (std::abs(ratio - 1) > worst) worst = std::abs(ratio - 1), ratio_seen = ratio;
    EXPECT_NEAR(ratio, 1.0, 1e-3) << "a = " << a;
  }
  std::printf("eq. 23 on a lattice: V / dx^2 = %.7f (largest departure)\n", ratio_seen);
}

TEST(KernelSumVolumes, SumToTheDomainAreaOnAGradedLattice) {
  // The fluid cells tile [0,1]^2 (area 1). Eq. 23 gives each particle the
  // inverse of its number density, which on a smoothly graded set is the
  // local cell area up to the kernel's smoothing of the grading: with a
  // spacing changing by a factor 1.86 over half the domain, the relative
  // change of spacing across a support (~6 s) is about 10 %, and its
  // curvature leaves an O((h/L)^2) error. Measured at n = 40 (printed): sum
  // 0.99938, worst particle 0.22 % off its cell area. Bounds 3e-3 on the sum
  // and 1 % per particle.
  ParticleSet p = graded_lattice(40, 0.3);
  std::vector<double> cell_area = p.volume;
  const NeighbourPairs pairs = find_neighbour_pairs(p, h_over_dx);
  assign_kernel_sum_volumes(p, pairs, h_over_dx);
  double total = 0, worst = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != ParticleKind::fluid) continue;
    total += p.volume[a];
    worst = std::max(worst, std::abs(p.volume[a] / cell_area[a] - 1));
  }
  std::printf("eq. 23 on a graded lattice (n = 40): sum V = %.6f, worst |V/cell - 1| = %.4f\n", total, worst);
  EXPECT_NEAR(total, 1.0, 3e-3);
  EXPECT_LT(worst, 0.01);
}

TEST(PairSmoothingLength, IsSymmetricAndFollowsTheLocalSpacing) {
  const ParticleSet p = graded_lattice(24, 0.3);
  const NeighbourPairs pairs = find_neighbour_pairs(p, h_over_dx);
  // W_ab = W_ba and grad_a W_ab = -grad_b W_ba, to round-off; h_ab the mean.
  for (std::size_t a = 0; a < p.size(); ++a) {
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const auto b = static_cast<std::size_t>(pairs.neighbour[k]);
      EXPECT_DOUBLE_EQ(pairs.h[k], 0.5 * h_over_dx * (p.spacing[a] + p.spacing[b]));
      const auto first = pairs.neighbour.begin() + static_cast<long>(pairs.offset[b]);
      const auto last = pairs.neighbour.begin() + static_cast<long>(pairs.offset[b + 1]);
      const auto it = std::find(first, last, static_cast<int>(a));
      ASSERT_NE(it, last) << "pair (" << a << ", " << b << ") has no mirror (" << b << ", " << a << ")";
      const auto m = static_cast<std::size_t>(it - pairs.neighbour.begin());
      EXPECT_NEAR(pairs.w[m], pairs.w[k], 1e-12 * pairs.w[k]);
      EXPECT_NEAR(pairs.gx[m], -pairs.gx[k], 1e-9 * (std::abs(pairs.gx[k]) + std::abs(pairs.gy[k])));
    }
  }
  // The support scales with the spacing: a refined particle and a coarse one
  // have neighbour counts within 25 % of each other (a fixed h would give
  // counts in the ratio of their spacings squared, 3.5).
  const auto interior = deep_interior(p);
  std::size_t fewest = 1000, most = 0;
  for (const int a : interior) {
    const std::size_t count = pairs.offset[a + 1] - pairs.offset[a];
    fewest = std::min(fewest, count);
    most = std::max(most, count);
  }
  EXPECT_LT(static_cast<double>(most) / static_cast<double>(fewest), 1.25) << fewest << " to " << most;
}

TEST(GradientCorrection, MakesTheGradientExactForLinearFieldsOnAGradedSet) {
  // Uncorrected, the SPH gradient of a linear field on a graded set is off by
  // the local first-moment error (a few %: printed); corrected, it is exact
  // to round-off (~1e-12 for O(1) fields and |grad W| sums ~ 3/h ~ 100).
  ParticleSet p = graded_lattice(30, 0.3);
  CaseConfig::Kernel kernel;
  const SphOperators plain = build_sph_operators(p, kernel, PressureGradient::difference);
  kernel.gradient_correction = GradientCorrection::linear;
  const SphOperators corrected = build_sph_operators(p, kernel, PressureGradient::difference);
  EXPECT_EQ(corrected.uncorrected_rows, 0u);
  const Eigen::VectorXd phi = sample(p, [](double x, double y) { return 0.3 + 1.7 * x - 0.9 * y; });
  const Eigen::VectorXd gx = corrected.gradient().x * phi, gy = corrected.gradient().y * phi;
  const Eigen::VectorXd gx0 = plain.gradient().x * phi;
  double plain_error = 0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != ParticleKind::fluid) continue;
    EXPECT_NEAR(gx[static_cast<Eigen::Index>(a)], 1.7, 1e-10) << "a = " << a;
    EXPECT_NEAR(gy[static_cast<Eigen::Index>(a)], -0.9, 1e-10) << "a = " << a;
    plain_error = std::max(plain_error, std::abs(gx0[static_cast<Eigen::Index>(a)] / 1.7 - 1));
  }
  std::printf("graded lattice: largest relative error of the uncorrected gradient %.3e\n", plain_error);
  EXPECT_GT(plain_error, 1e-3);  // the correction has something to correct
}

TEST(GradientCorrection, LeavesALatticeInteriorAsItWasUpToTheLatticeMoment) {
  // On a uniform lattice interior M = m I (m = 1 + 2.49e-3, see the operator
  // tests), so the correction only divides by m.
  ParticleSet p = graded_lattice(20, 0.0);
  p.spacing.clear();
  CaseConfig::Kernel kernel;
  const SphOperators plain = build_sph_operators(p, kernel, PressureGradient::difference);
  kernel.gradient_correction = GradientCorrection::linear;
  const SphOperators corrected = build_sph_operators(p, kernel, PressureGradient::difference);
  const Eigen::VectorXd phi = sample(p, [](double x, double y) { return std::sin(3 * x) * std::cos(2 * y); });
  const Eigen::VectorXd a0 = plain.gradient().x * phi, a1 = corrected.gradient().x * phi;
  for (const int a : deep_interior(p)) EXPECT_NEAR(a1[a] * 1.00249, a0[a], 2e-4 * (std::abs(a0[a]) + 1e-3)) << a;
}

TEST(NonUniformLaplacian, HasABoundedGradingErrorThatDoesNotVanish) {
  // The Morris Laplacian with h_ab of lap(x^2 + y^2) = 4 on the graded set
  // with eq. 23 volumes. Off a lattice the scheme is not consistent (Fatehi &
  // Manzari 2011): the first moment sum_b V_b x_ab F_ab no longer cancels, and
  // its part from the grading is of order (ds/dx)/s, which does not shrink
  // as the set is refined at a fixed grading profile. So the error is a fixed
  // fraction set by how fast the spacing changes, not a discretisation error.
  // Measured worst relative errors in the deep interior (printed): n = 20,
  // 40, 80: 0.040, 0.056, 0.037 for a spacing ratio of 1.86 over half the
  // domain. Bound 8 % at every n: what a user's graded mesh should expect, and
  // the reason the mesh reader rejects spacing jumps between neighbours.
  const int sizes[3] = {20, 40, 80};
  double worst[3] = {0, 0, 0};
  for (int s = 0; s < 3; ++s) {
    ParticleSet p = graded_lattice(sizes[s], 0.3);
    const SphOperators ops = build_sph_operators(p, CaseConfig::Kernel{}, PressureGradient::difference);
    const Eigen::VectorXd phi = sample(p, [](double x, double y) { return x * x + y * y; });
    const Eigen::VectorXd lap = ops.laplacian * phi;
    for (const int a : deep_interior(p)) worst[s] = std::max(worst[s], std::abs(lap[a] / 4.0 - 1));
    EXPECT_LT(worst[s], 0.08) << "n = " << sizes[s];
  }
  std::printf("graded lattice: worst relative error of lap(x^2 + y^2): n = 20: %.4f, 40: %.4f, 80: %.4f\n", worst[0],
              worst[1], worst[2]);
}

TEST(NonUniformLaplacian, NormalisedRowsAreExactForTheRadialQuadratic) {
  // kernel.laplacian_correction = "normalised" scales each row so that
  // L |x - x_a|^2 = 4 on any set, the graded one included (where the plain
  // rows are 4-6 % off, previous test). Other quadratics (x^2 - y^2) keep the
  // grading error: the scaling is one number per row.
  ParticleSet p = graded_lattice(40, 0.3);
  CaseConfig::Kernel kernel;
  kernel.laplacian_correction = LaplacianCorrection::normalised;
  const SphOperators ops = build_sph_operators(p, kernel, PressureGradient::difference);
  for (const int a : deep_interior(p)) {
    const auto ua = static_cast<std::size_t>(a);
    const Eigen::VectorXd r2 = sample(p, [&](double x, double y) {
      return (x - p.x[ua]) * (x - p.x[ua]) + (y - p.y[ua]) * (y - p.y[ua]);
    });
    EXPECT_NEAR(ops.laplacian.row(a).dot(r2), 4.0, 1e-9) << "a = " << a;
  }
}

TEST(NonUniformLaplacian, QuadraticRowsAreExactForEveryQuadraticOnAJitteredSet) {
  // kernel.laplacian_correction = "quadratic" (Fatehi & Manzari 2011): on the
  // graded set with every particle moved by up to 0.25 of its spacing in a
  // random direction (an irregular support, like a mesh's), each fluid row is
  // exact for x^2, xy, y^2 and so for every quadratic, to round-off (O(1)
  // fields, row sums ~ 1/h^2 ~ 1e3: 1e-8). The normalised rows, exact for
  // |x - x_a|^2 only, are off on x^2 - y^2 by their first moment times its
  // gradient (measured 10.8, printed), the consistent rows (first moment
  // removed, then normalised) by the second moment's anisotropy (0.24);
  // bound 1e-2 for both: the correction has something to correct.
  ParticleSet p = graded_lattice(24, 0.3);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t a = 0; a < p.size(); ++a) {
    p.x[a] += 0.25 * p.spacing[a] * unit(random);
    p.y[a] += 0.25 * p.spacing[a] * unit(random);
  }
  const auto quadratic = [](double x, double y) { return 0.7 * x * x - 1.3 * x * y - 0.4 * y * y + 0.5 * x - y + 2; };
  const double exact = 2 * 0.7 - 2 * 0.4;
  const Eigen::VectorXd phi = sample(p, quadratic);
  const Eigen::VectorXd saddle = sample(p, [](double x, double y) { return x * x - y * y; });
  double worst_scalar[2] = {0, 0};
  const LaplacianCorrection scalar[2] = {LaplacianCorrection::normalised, LaplacianCorrection::consistent};
  for (int s = 0; s < 2; ++s) {
    CaseConfig::Kernel kernel;
    kernel.laplacian_correction = scalar[s];
    const SphOperators ops = build_sph_operators(p, kernel, PressureGradient::difference);
    const Eigen::VectorXd lap = ops.laplacian * saddle;
    for (std::size_t a = 0; a < p.size(); ++a)
      if (p.kind[a] == ParticleKind::fluid)
        worst_scalar[s] = std::max(worst_scalar[s], std::abs(lap[static_cast<Eigen::Index>(a)]) / 2.0);
  }
  CaseConfig::Kernel kernel;
  kernel.laplacian_correction = LaplacianCorrection::quadratic;
  const SphOperators ops = build_sph_operators(p, kernel, PressureGradient::difference);
  const Eigen::VectorXd lap = ops.laplacian * phi, lap_saddle = ops.laplacian * saddle;
  for (std::size_t a = 0; a < p.size(); ++a) {
    if (p.kind[a] != ParticleKind::fluid) continue;
    const auto i = static_cast<Eigen::Index>(a);
    EXPECT_NEAR(lap[i], exact, 1e-8) << "a = " << a;
    EXPECT_NEAR(lap_saddle[i], 0.0, 1e-8) << "a = " << a;
    EXPECT_NEAR(ops.laplacian.row(i).sum(), 0.0, 1e-8) << "a = " << a;  // constants
  }
  std::printf("jittered graded set: largest |L(x^2 - y^2)| / 2: normalised %.3e, consistent %.3e\n",
              worst_scalar[0], worst_scalar[1]);
  EXPECT_GT(worst_scalar[0], 1e-2);
  EXPECT_GT(worst_scalar[1], 1e-2);
}

TEST(MomentumExchange, InternalPartVanishesForAntisymmetricPairTermsOnly) {
  // operators/momentum_exchange.hpp on the graded set, F = the fluid: the
  // symmetric gradient and the plain Morris Laplacian exchange momentum in
  // equal and opposite amounts (internal part 0 to round-off, against a net
  // of O(1)); the corrected gradient and the quadratic Laplacian do not
  // (printed; > 1e-4 of the net).
  ParticleSet p = graded_lattice(24, 0.3);
  std::vector<char> fluid(p.size());
  for (std::size_t a = 0; a < p.size(); ++a) fluid[a] = p.kind[a] == ParticleKind::fluid;
  const Eigen::VectorXd f = sample(p, [](double x, double y) { return std::sin(2 * x + 0.5) * std::cos(y) + x * x; });
  CaseConfig::Kernel kernel;
  const SphOperators plain = build_sph_operators(p, kernel, PressureGradient::symmetric);
  const ForceSum g = force_sum(plain.gradient().x, f, fluid, p.volume, +1.0);
  const ForceSum l = force_sum(plain.laplacian, f, fluid, p.volume, -1.0);
  EXPECT_LT(std::abs(g.internal), 1e-12 * std::abs(g.net) + 1e-13);
  EXPECT_LT(std::abs(l.internal), 1e-10 * std::abs(l.net));
  EXPECT_GT(std::abs(g.net), 0.1);
  EXPECT_GT(std::abs(l.net), 0.1);
  kernel.gradient_correction = GradientCorrection::linear;
  kernel.laplacian_correction = LaplacianCorrection::quadratic;
  const SphOperators corrected = build_sph_operators(p, kernel, PressureGradient::difference);
  const ForceSum gc = force_sum(corrected.gradient().x, f, fluid, p.volume, -1.0);
  const ForceSum lc = force_sum(corrected.laplacian, f, fluid, p.volume, -1.0);
  std::printf("graded set: internal / net: symmetric G %.1e, Morris L %.1e; corrected G %.1e, quadratic L %.1e\n",
              g.internal / g.net, l.internal / l.net, gc.internal / gc.net, lc.internal / lc.net);
  EXPECT_GT(std::abs(gc.internal), 1e-4 * std::abs(gc.net));
  EXPECT_GT(std::abs(lc.internal), 1e-4 * std::abs(lc.net));
}

// The graded set jittered by up to 0.25 of the spacing (irregular supports,
// like a mesh's), for the operators by rows below.
ParticleSet jittered_graded_lattice(int n) {
  ParticleSet p = graded_lattice(n, 0.3);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t a = 0; a < p.size(); ++a) {
    p.x[a] += 0.25 * p.spacing[a] * unit(random);
    p.y[a] += 0.25 * p.spacing[a] * unit(random);
  }
  return p;
}

// A search of rows [first, end) gives those rows of the whole search, entry
// for entry, and leaves the others empty; count_neighbours gives every row's
// length without storing the pairs.
TEST(OperatorRows, SearchByRowsGivesTheWholeSearchsRows) {
  const ParticleSet p = jittered_graded_lattice(20);
  const NeighbourPairs whole = find_neighbour_pairs(p, h_over_dx);
  const std::vector<int> counts = count_neighbours(p, h_over_dx);
  ASSERT_EQ(counts.size(), p.size());
  for (std::size_t a = 0; a < p.size(); ++a)
    ASSERT_EQ(static_cast<std::size_t>(counts[a]), whole.offset[a + 1] - whole.offset[a]) << "particle " << a;
  const std::size_t first = p.size() / 3, end = 2 * p.size() / 3;
  const NeighbourPairs rows = find_neighbour_pairs(p, h_over_dx, first, end);
  ASSERT_EQ(rows.rows(), p.size());
  for (std::size_t a = 0; a < p.size(); ++a) {
    const std::size_t length = rows.offset[a + 1] - rows.offset[a];
    EXPECT_EQ(rows.searched(a), a >= first && a < end);
    if (!rows.searched(a)) {
      ASSERT_EQ(length, 0u) << "particle " << a;
      continue;
    }
    ASSERT_EQ(length, whole.offset[a + 1] - whole.offset[a]) << "particle " << a;
    for (std::size_t i = 0; i < length; ++i) {
      const std::size_t k = rows.offset[a] + i, K = whole.offset[a] + i;
      ASSERT_EQ(rows.neighbour[k], whole.neighbour[K]);
      ASSERT_EQ(rows.w[k], whole.w[K]);
      ASSERT_EQ(rows.gx[k], whole.gx[K]);
      ASSERT_EQ(rows.gy[k], whole.gy[K]);
      ASSERT_EQ(rows.h[k], whole.h[K]);
    }
  }
  EXPECT_THROW(find_neighbour_pairs(p, h_over_dx, 5, p.size() + 1), std::invalid_argument);
}

// The operators built by rows, on each rank its block of a split balanced
// by the rows' entries: the eq. 23 volumes (computed by blocks, gathered),
// and each of this rank's rows of L (quadratic correction), D (gradient
// correction) and the symmetric G equal to the whole build's bit for bit,
// every other row empty; the pair and uncorrected-row counts are the whole
// set's. On one rank the split is the whole set and the build is the whole one.
// The same for the build in blocks of 37 rows, which keeps no pairs (a block
// size that divides no rank's rows, so the last block of each is short).
TEST(OperatorRows, EachRankBuildsTheWholeOperatorsRows) {
  petsc_require();
  const ParticleSet particles = jittered_graded_lattice(20);
  OperatorOptions kernel;
  kernel.h_over_dx = h_over_dx;
  kernel.gradient_correction = GradientCorrection::linear;
  kernel.laplacian_correction = LaplacianCorrection::quadratic;
  ParticleSet whole_set = particles, row_set = particles, block_set = particles;
  const SphOperators whole = build_sph_operators(whole_set, kernel, PressureGradient::symmetric);
  const std::vector<int> counts = count_neighbours(particles, h_over_dx);
  std::vector<double> weights(particles.size(), 1.0);
  for (std::size_t a = 0; a < particles.size(); ++a)
    if (carries_equations(particles.kind[a])) weights[a] += 1.0 + counts[a];
  const RowSplit split = RowSplit::balanced(weights);
  EXPECT_EQ(split.distributed(), process_count() > 1);
  const SphOperators rows = build_sph_operators(row_set, kernel, PressureGradient::symmetric,
                                                VolumeRule::kernel_sum_if_non_uniform, split);
  const SphOperators blocks = build_sph_operators_in_blocks(block_set, kernel, PressureGradient::symmetric,
                                                            VolumeRule::kernel_sum_if_non_uniform, split, 37);
  EXPECT_EQ(blocks.pairs.size(), 0u);
  const std::pair<const SphOperators*, const ParticleSet*> builds[] = {{&rows, &row_set}, {&blocks, &block_set}};
  for (const auto& [build, set] : builds) {
    EXPECT_EQ(build->pair_count, whole.pair_count);
    EXPECT_EQ(build->uncorrected_rows, whole.uncorrected_rows);
    for (std::size_t a = 0; a < particles.size(); ++a) ASSERT_EQ(set->volume[a], whole_set.volume[a]) << "particle " << a;
    const VectorOperatorView d = build->divergence(), g = build->gradient(), d0 = whole.divergence(), g0 = whole.gradient();
    const SparseView l(build->laplacian), l0(whole.laplacian);
    EXPECT_NE(g.x.valuePtr(), d.x.valuePtr());  // the symmetric G, not D
    const std::pair<const SparseView*, const SparseView*> operators[] = {
        {&l, &l0}, {&d.x, &d0.x}, {&d.y, &d0.y}, {&g.x, &g0.x}, {&g.y, &g0.y}};
    for (const auto& [mine, reference] : operators) {
      ASSERT_EQ(mine->rows(), reference->rows());
      ASSERT_TRUE(mine->isCompressed());
      for (Eigen::Index a = 0; a < mine->rows(); ++a) {
        const bool owned = split.owns(a);
        const Eigen::Index length = mine->outerIndexPtr()[a + 1] - mine->outerIndexPtr()[a];
        if (!owned) {
          ASSERT_EQ(length, 0) << "row " << a << " is another rank's";
          continue;
        }
        ASSERT_EQ(length, reference->outerIndexPtr()[a + 1] - reference->outerIndexPtr()[a]) << "row " << a;
        for (Eigen::Index i = 0; i < length; ++i) {
          ASSERT_EQ(mine->innerIndexPtr()[mine->outerIndexPtr()[a] + i], reference->innerIndexPtr()[reference->outerIndexPtr()[a] + i]);
          ASSERT_EQ(mine->valuePtr()[mine->outerIndexPtr()[a] + i], reference->valuePtr()[reference->outerIndexPtr()[a] + i])
              << "row " << a;
        }
      }
    }
  }
  EXPECT_TRUE(same_pattern(blocks.laplacian, blocks.divergence().x));
}

}  // namespace
}  // namespace eisph
