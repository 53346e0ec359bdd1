// Tests of the SPH operator matrices (divergence, symmetric gradient,
// Laplacian) on the uniform cavity lattice, and of the MLS interpolation.
//
// On an interior node of a uniform lattice the stencil is point-symmetric, so
// for a field phi with Taylor expansion phi_b = phi_a - grad phi . x_ab + 1/2 x_ab^T H x_ab:
//   sum_b V_b (phi_b - phi_a) grad_a W_ab = M grad phi_a    (the quadratic terms are
//                                                            odd in x_ab and cancel)
//   M = -sum_b V_b x_ab (x) grad_a W_ab = m I             (m: lattice first moment)
// so divergence and gradient are exact for linear AND quadratic fields up to
// the fixed lattice factor m = 1 + 2.49e-3 at h = 1.2 dx (not exactly 1: the
// lattice sum only approximates the integral). Likewise the Laplacian returns
// Lambda tr(H) with Lambda = -1/2 sum_b V_b r^3 W'(r) / (r^2 + eta^2).
#include "operators/sph_operators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "geometry/cavity.hpp"
#include "kernel/quartic_kernel.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/mls_interpolation.hpp"

namespace eisph {
namespace {

constexpr double h_over_dx = 1.2, eta_over_h = 0.1;

struct Lattice {
  ParticleSet particles;
  QuarticKernel kernel;
  NeighbourPairs pairs;
  std::vector<int> interior;  // fluid particles at least 3 dx inside the walls
};

Lattice make_lattice(int n) {
  CavityGeometry g;
  g.n = n;
  ParticleSet p = make_cavity(g);
  const QuarticKernel k(h_over_dx * p.dx);
  NeighbourPairs pairs = find_neighbour_pairs(p, k);
  std::vector<int> interior;
  for (std::size_t a = 0; a < p.size(); ++a) {
    const long i = std::lround(p.x[a] / p.dx), j = std::lround(p.y[a] / p.dx);
    if (p.kind[a] == ParticleKind::fluid && i >= 3 && j >= 3 && i <= n - 3 && j <= n - 3)
      interior.push_back(static_cast<int>(a));
  }
  return {std::move(p), k, std::move(pairs), std::move(interior)};
}

using Field = std::function<double(double, double)>;

Eigen::VectorXd sample(const ParticleSet& p, const Field& f) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(p.size()));
  for (std::size_t a = 0; a < p.size(); ++a) out[static_cast<Eigen::Index>(a)] = f(p.x[a], p.y[a]);
  return out;
}

// Infinite-lattice sums at a node, from the kernel alone (independent of the
// neighbour search and operator assembly).
struct LatticeConstants {
  double m = 0;       // -sum V x_ab grad_x W_ab
  double lambda = 0;  // -1/2 sum V r^3 W' / (r^2 + eta^2)
};

LatticeConstants lattice_constants(double dx, double eta) {
  const QuarticKernel k(h_over_dx * dx);
  const double V = dx * dx;
  LatticeConstants c;
  for (int j = -4; j <= 4; ++j) {
    for (int i = -4; i <= 4; ++i) {
      if (i == 0 && j == 0) continue;
      const double rx = i * dx, ry = j * dx, r = std::hypot(rx, ry);
      const double dw = k.derivative(r);
      c.m -= V * rx * (dw * rx / r);
      c.lambda -= 0.5 * V * r * r * r * dw / (r * r + eta * eta);
    }
  }
  return c;
}

// The continuum value of lambda: int_0^{2.5h} 2 pi r (-1/2 r^3 W'/(r^2+eta^2)) dr,
// by composite Simpson (integrand smooth per piece; 3 x 2000 panels, error < 1e-13).
double continuum_lambda(double h, double eta) {
  const QuarticKernel k(h);
  const auto f = [&](double r) { return 2 * std::numbers::pi * r * (-0.5) * r * r * r * k.derivative(r) / (r * r + eta * eta); };
  double sum = 0;
  const double breaks[] = {0.0, 0.5 * h, 1.5 * h, 2.5 * h};
  for (int p = 0; p < 3; ++p) {
    constexpr int panels = 2000;
    const double a = breaks[p], w = (breaks[p + 1] - a) / panels;
    for (int s = 0; s < panels; ++s) {
      const double x0 = a + s * w;
      sum += w / 6 * (f(x0) + 4 * f(x0 + 0.5 * w) + f(x0 + w));
    }
  }
  return sum;
}

class OperatorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { lattice_ = new Lattice(make_lattice(20)); }
  static void TearDownTestSuite() {
    delete lattice_;
    lattice_ = nullptr;
  }
  static const Lattice& lat() { return *lattice_; }
  static inline Lattice* lattice_ = nullptr;
};

using OperatorDivergence = OperatorTest;
using OperatorGradient = OperatorTest;
using OperatorLaplacian = OperatorTest;

TEST_F(OperatorDivergence, LinearFieldIsExactUpToTheLatticeMoment) {
  const auto& L = lat();
  const double m = lattice_constants(L.particles.dx, 0).m;
  // Lattice first moment at h = 1.2 dx, measured 1 + 2.49e-3 (see KernelLatticeSums).
  EXPECT_NEAR(m, 1.0, 4e-3);
  const VectorOperator D = build_divergence(L.particles, L.pairs);
  const Eigen::VectorXd u = sample(L.particles, [](double x, double y) { return 0.3 + 1.7 * x - 0.9 * y; });
  const Eigen::VectorXd v = sample(L.particles, [](double x, double y) { return -0.4 + 0.6 * x + 2.3 * y; });
  const Eigen::VectorXd dux = D.x * u, dvy = D.y * v, div = dux + dvy;
  ASSERT_GT(L.interior.size(), 200u);
  for (const int a : L.interior) {
    // Round-off: field values O(1) with ulp ~4e-16, times sum_b V|grad W| ~ 3/h = 50: ~1e-13.
    EXPECT_NEAR(dux[a], 1.7 * m, 1e-12) << "a = " << a;  // the -0.9 y part drops out
    EXPECT_NEAR(dvy[a], 2.3 * m, 1e-12) << "a = " << a;  // the 0.6 x part drops out
    EXPECT_NEAR(div[a], 4.0 * m, 1e-12) << "a = " << a;
    // Against the exact divergence 4: the lattice-moment accuracy (4 * 4e-3).
    EXPECT_NEAR(div[a], 4.0, 1.6e-2) << "a = " << a;
  }
}

TEST_F(OperatorDivergence, QuadraticFieldIsExactUpToTheLatticeMoment) {
  const auto& L = lat();
  const double m = lattice_constants(L.particles.dx, 0).m;
  const VectorOperator D = build_divergence(L.particles, L.pairs);
  // div = (2x - 0.5y) + (1.1x + 2y) = 3.1x + 1.5y
  const Eigen::VectorXd u = sample(L.particles, [](double x, double y) { return x * x - 0.5 * x * y + 0.3 * y * y; });
  const Eigen::VectorXd v = sample(L.particles, [](double x, double y) { return -0.7 * x * x + 1.1 * x * y + y * y; });
  const Eigen::VectorXd div = D.x * u + D.y * v;
  for (const int a : L.interior) {
    const auto ua = static_cast<std::size_t>(a);
    const double exact = 3.1 * L.particles.x[ua] + 1.5 * L.particles.y[ua];
    // Exact by the point symmetry of the stencil (second-order terms odd in x_ab); round-off as above.
    EXPECT_NEAR(div[a], m * exact, 1e-12) << "a = " << a;
  }
}

TEST_F(OperatorDivergence, RowsSumToZeroAndDummyRowsAreEmpty) {
  const auto& L = lat();
  const VectorOperator D = build_divergence(L.particles, L.pairs);
  for (const SparseMatrix* M : {&D.x, &D.y}) {
    for (Eigen::Index a = 0; a < M->rows(); ++a) {
      double sum = 0, abs_sum = 0;
      for (SparseMatrix::InnerIterator it(*M, a); it; ++it) {
        sum += it.value();
        abs_sum += std::abs(it.value());
      }
      if (L.particles.kind[static_cast<std::size_t>(a)] == ParticleKind::dummy) {
        EXPECT_EQ(M->row(a).nonZeros(), 0) << "a = " << a;
      } else {
        EXPECT_GT(abs_sum, 0.0);
        EXPECT_NEAR(sum, 0.0, 1e-14 * abs_sum) << "a = " << a;  // div of a constant: round-off
      }
    }
  }
}

TEST_F(OperatorGradient, LinearAndQuadraticFieldsAreExactUpToTheLatticeMoment) {
  const auto& L = lat();
  const double m = lattice_constants(L.particles.dx, 0).m;
  const VectorOperator G = build_symmetric_gradient(L.particles, L.pairs);
  // (p_a + p_b) = 2 p_a + (p_b - p_a): the 2 p_a sum_b V grad W_ab part vanishes
  // on a full symmetric stencil, so a large constant (100) must not show.
  const Eigen::VectorXd p = sample(L.particles, [](double x, double y) { return 100 + 1.7 * x - 0.9 * y; });
  const Eigen::VectorXd gx = G.x * p, gy = G.y * p;
  const Eigen::VectorXd q = sample(L.particles, [](double x, double y) { return x * x - 0.8 * x * y + 2 * y * y; });
  const Eigen::VectorXd qx = G.x * q, qy = G.y * q;
  for (const int a : L.interior) {
    const auto ua = static_cast<std::size_t>(a);
    const double x = L.particles.x[ua], y = L.particles.y[ua];
    // Round-off: 2 p_a sum V grad W with p_a = 100: ~100 * 1e-16 * 50 = 5e-13.
    EXPECT_NEAR(gx[a], 1.7 * m, 1e-11) << "a = " << a;
    EXPECT_NEAR(gy[a], -0.9 * m, 1e-11) << "a = " << a;
    EXPECT_NEAR(qx[a], m * (2 * x - 0.8 * y), 1e-12) << "a = " << a;
    EXPECT_NEAR(qy[a], m * (-0.8 * x + 4 * y), 1e-12) << "a = " << a;
  }
}

TEST_F(OperatorLaplacian, QuadraticFieldCarriesAFixedEtaBias) {
  const auto& L = lat();
  const double h = L.kernel.h(), eta = eta_over_h * h;
  const SparseMatrix lap = build_laplacian(L.particles, L.pairs, eta_over_h);
  const Eigen::VectorXd phi = sample(L.particles, [](double x, double y) { return x * x + 2 * y * y; });
  const Eigen::VectorXd lphi = lap * phi;
  const double lambda = lattice_constants(L.particles.dx, eta).lambda;
  for (const int a : L.interior) {
    // lap(x^2 + 2y^2) = 6 Lambda exactly; round-off: phi ~ 3, ulp 4e-16, sum_b |L_ab| ~ 2/dx^2 ~ 1e3: ~1e-12.
    EXPECT_NEAR(lphi[a], 6 * lambda, 1e-10) << "a = " << a;
  }
  // The eta bias: for eta = 0, Lambda_cont = int 2 pi r W dr = 1 (by parts); with eta,
  //   Lambda_cont - 1 = int pi r^2 W' eta^2/(r^2 + eta^2) dr -> eta^2 int pi W' dr = -pi eta^2 W(0)
  //                   = -(1380/1199) (eta/h)^2   (W(0) = 96 * 14.375 / (1199 pi h^2)),
  // with a relative correction O((eta/h)^2 log(h/eta)).
  const double leading = -1380.0 / 1199.0 * eta_over_h * eta_over_h;
  const double cont = continuum_lambda(h, eta), cont_small = continuum_lambda(h, 0.01 * h);
  std::printf("Laplacian: lattice Lambda - 1 = %.4e; continuum bias Lambda_cont - 1 = %.4e at eta = 0.1h "
              "(leading term %.4e, ratio %.4f); ratio at eta = 0.01h: %.5f\n",
              lambda - 1, cont - 1, leading, (cont - 1) / leading, (cont_small - 1) / (-1380.0 / 1199.0 * 1e-4));
  // Quadrature error < 1e-12; the measured value -1.10167e-2.
  EXPECT_NEAR(cont - 1, -1.10167e-2, 1e-7);
  // Against the leading term: measured ratios 0.9572 (eta = 0.1h) and 0.99910 (eta = 0.01h);
  // the correction (eta/h)^2 log(h/eta) is ~2e-2 and ~5e-4 there, so bounds 6 % and 0.2 %.
  EXPECT_NEAR((cont - 1) / leading, 1.0, 0.06);
  EXPECT_NEAR((cont_small - 1) / (-1380.0 / 1199.0 * 1e-4), 1.0, 2e-3);
  // The lattice value: bias plus lattice-sum error (measured Lambda - 1 = -6.22e-3,
  // Lambda - Lambda_cont = +4.8e-3). Relative error of the operator < 2 %.
  EXPECT_LT(std::abs(lambda - 1), 0.02);
  EXPECT_NEAR(lambda, cont, 7e-3);
  EXPECT_NEAR(lphi[L.interior.front()] / 6, 1 - 6.22e-3, 1e-5);  // the measured value itself
}

TEST_F(OperatorLaplacian, NormalisedIsExactForQuadraticsOnEveryRowOfTheLattice) {
  // Each row scaled by 4 / L|x - x_a|^2: on the lattice every row that carries
  // equations (walls included: 4 dummy layers fill the 3 dx support) is
  // point-symmetric, so L (x^2 + 2 y^2) = 6 and L (x y) = 0 exactly, where the
  // plain Laplacian gives 6 Lambda = 6 (1 - 6.22e-3) (previous test).
  const auto& L = lat();
  const SparseMatrix lap = build_laplacian(L.particles, L.pairs, eta_over_h, LaplacianCorrection::normalised);
  const Eigen::VectorXd quadratic = lap * sample(L.particles, [](double x, double y) { return x * x + 2 * y * y; });
  const Eigen::VectorXd mixed = lap * sample(L.particles, [](double x, double y) { return x * y - 0.4 * x + y; });
  std::size_t rows = 0;
  for (std::size_t a = 0; a < L.particles.size(); ++a) {
    if (!carries_equations(L.particles.kind[a])) continue;
    ++rows;
    const auto e = static_cast<Eigen::Index>(a);
    EXPECT_NEAR(quadratic[e], 6.0, 1e-10) << "a = " << a;  // round-off as above
    EXPECT_NEAR(mixed[e], 0.0, 1e-10) << "a = " << a;
  }
  EXPECT_EQ(rows, 21u * 21u);
}

TEST_F(OperatorLaplacian, LinearFieldGivesZero) {
  const auto& L = lat();
  const SparseMatrix lap = build_laplacian(L.particles, L.pairs, eta_over_h);
  const Eigen::VectorXd phi = sample(L.particles, [](double x, double y) { return 2.5 - 3.1 * x + 1.3 * y; });
  const Eigen::VectorXd lphi = lap * phi;
  for (const int a : L.interior) EXPECT_NEAR(lphi[a], 0.0, 1e-10) << "a = " << a;  // round-off as above
}

TEST(OperatorLaplacianResolution, BiasIsTheSameFactorAtTwoResolutions) {
  // Lambda depends only on h/dx and eta/h, so the relative error must not change with dx.
  std::vector<double> lambdas;
  for (const int n : {20, 40}) {
    const Lattice L = make_lattice(n);
    const SparseMatrix lap = build_laplacian(L.particles, L.pairs, eta_over_h);
    const Eigen::VectorXd lphi = lap * sample(L.particles, [](double x, double y) { return x * x + 2 * y * y; });
    double lo = 1e300, hi = -1e300;
    for (const int a : L.interior) {
      lo = std::min(lo, lphi[a] / 6);
      hi = std::max(hi, lphi[a] / 6);
    }
    EXPECT_LT(hi - lo, 1e-10) << "n = " << n;  // one value at every interior node (round-off)
    lambdas.push_back(0.5 * (lo + hi));
  }
  std::printf("Laplacian relative error: n = 20: %.6e, n = 40: %.6e\n", lambdas[0] - 1, lambdas[1] - 1);
  EXPECT_NEAR(lambdas[0], lambdas[1], 1e-9);  // round-off grows as 1/dx^2 (x4 at n = 40)
  EXPECT_LT(std::abs(lambdas[0] - 1), 0.02);
}

TEST_F(OperatorLaplacian, RowsSumToZeroAndDummyRowsAreEmpty) {
  const auto& L = lat();
  const SparseMatrix lap = build_laplacian(L.particles, L.pairs, eta_over_h);
  std::size_t carrying = 0;
  for (Eigen::Index a = 0; a < lap.rows(); ++a) {
    double sum = 0, abs_sum = 0;
    for (SparseMatrix::InnerIterator it(lap, a); it; ++it) {
      sum += it.value();
      abs_sum += std::abs(it.value());
    }
    const auto ua = static_cast<std::size_t>(a);
    if (L.particles.kind[ua] == ParticleKind::dummy) {
      EXPECT_EQ(lap.row(a).nonZeros(), 0) << "a = " << a;
    } else {
      ++carrying;
      EXPECT_EQ(lap.row(a).nonZeros(), static_cast<Eigen::Index>(L.pairs.offset[ua + 1] - L.pairs.offset[ua] + 1));
      EXPECT_LT(lap.coeff(a, a), 0.0);  // diagonal sum_b c_ab with c_ab <= 0
      EXPECT_NEAR(sum, 0.0, 1e-14 * abs_sum) << "a = " << a;  // diag = -sum of off-diagonals: round-off
    }
  }
  EXPECT_EQ(carrying, 21u * 21u);
}

// ---------------------------------------------------------------------------
// MLS interpolation

TEST(MlsInterpolation, ReproducesQuadraticsEverywhereInTheCavity) {
  CavityGeometry g;
  g.n = 20;
  const ParticleSet p = make_cavity(g);
  const QuarticKernel k(h_over_dx * p.dx);
  std::vector<SamplePoint> points = {
      {0, 0}, {1, 0}, {0, 1}, {1, 1},                       // corners
      {0.5, 0}, {0, 0.37}, {1, 0.81}, {0.123, 1},           // on the walls
      {0.25, 0.5}, {0.5, 0.5}, {p.dx, p.dx}, {0.5, 0.012},  // lattice nodes, near a wall
  };
  std::mt19937_64 rng(20240601);
  const auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  for (int s = 0; s < 40; ++s) points.push_back({uniform(), uniform()});

  const SparseMatrix M = build_mls_interpolation(p, k, points);
  ASSERT_EQ(M.rows(), static_cast<Eigen::Index>(points.size()));
  ASSERT_EQ(M.cols(), static_cast<Eigen::Index>(p.size()));
  const auto f = [](double x, double y) { return 0.7 - 1.1 * x + 0.4 * y + 2 * x * x - 1.5 * x * y + 0.8 * y * y; };
  const Eigen::VectorXd values = M * sample(p, f);
  const Eigen::VectorXd ones = M * Eigen::VectorXd::Ones(static_cast<Eigen::Index>(p.size()));
  for (std::size_t s = 0; s < points.size(); ++s) {
    const auto e = static_cast<Eigen::Index>(s);
    // Exact for quadratics; round-off through the 6x6 moment solve (scaled basis, cond ~1e3).
    EXPECT_NEAR(values[e], f(points[s].x, points[s].y), 1e-10) << "at (" << points[s].x << ", " << points[s].y << ")";
    EXPECT_NEAR(ones[e], 1.0, 1e-12);
  }
}

TEST(MlsInterpolation, ThrowsWithoutParticlesAround) {
  CavityGeometry g;
  g.n = 10;
  const ParticleSet p = make_cavity(g);
  const QuarticKernel k(h_over_dx * p.dx);
  EXPECT_THROW(build_mls_interpolation(p, k, {{5.0, 5.0}}), std::runtime_error);
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

TEST(OperatorGradientForms, DifferenceFormIsZeroForAConstantOnAnyDistribution) {
  // A jittered lattice (no symmetric support): the symmetric form of eq. 16
  // turns p = 1 into 2 sum_b V_b grad W_ab != 0; the difference form gives 0.
  ParticleSet p;
  p.dx = 0.1;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) p.add((i + jitter(rng)) * p.dx, (j + jitter(rng)) * p.dx, p.dx * p.dx, ParticleKind::fluid);
  const NeighbourPairs pairs = find_neighbour_pairs(p, QuarticKernel(1.2 * p.dx));
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(p.size()));
  const VectorOperator difference = build_difference_gradient(p, pairs), symmetric = build_symmetric_gradient(p, pairs);
  EXPECT_LT((difference.x * one).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((difference.y * one).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((symmetric.x * one).cwiseAbs().maxCoeff(), 0.1);  // O(1/dx) where the support is lopsided
}

}  // namespace
}  // namespace eisph
