// Tests of the pressure Poisson solver on the cavity matrix A = S L P (the SPH
// Laplacian on the unknowns with the dummy columns folded onto their links, as
// make_poisson_solver in solver/eisph_solver.cpp builds it), and of the time
// step formula.
#include "linalg/poisson_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "boundary/boundary_conditions.hpp"
#include "case/case_config.hpp"
#include "geometry/cavity.hpp"
#include "kernel/quartic_kernel.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/sph_operators.hpp"
#include "solver/time_step.hpp"

namespace eisph {
namespace {

struct CavitySystem {
  ParticleSet particles;
  std::vector<int> unknowns;  // particle of each unknown
  PoissonSolver::Matrix A;    // unknowns x unknowns
  PoissonSolver::Matrix A_s;  // its couplings among unknowns alone
  Eigen::VectorXd weights;    // fluid volumes, normalised (the zero-mean condition)
};

CavitySystem cavity_system(int n) {
  const CaseConfig config;
  CavityGeometry g;
  g.n = n;
  ParticleSet p = make_cavity(g);
  const QuarticKernel kernel(config.kernel.h_over_dx * p.dx);
  const NeighbourPairs pairs = find_neighbour_pairs(p, kernel);
  const SparseMatrix laplacian = build_laplacian(p, pairs, config.kernel.eta_over_h);
  const BoundaryConditions boundary(p, config.solver.dummy_velocity);
  PressureSystem system = fold_pressure_system(laplacian, boundary, p);
  const std::vector<int> unknowns = boundary.unknown_particles();
  return {std::move(p), unknowns, std::move(system.A), std::move(system.A_s), std::move(system.mean_weights)};
}

PoissonSolverOptions settings(PressureSolver which) {
  PoissonSolverOptions s;
  s.kind = which;
  s.tolerance = 1e-12;
  return s;
}

// A deterministic, unstructured q* (O(1) entries).
Eigen::VectorXd some_vector(Eigen::Index n) {
  Eigen::VectorXd q(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto x = static_cast<double>(i);
    q[i] = std::sin(1.7 * x) + 0.3 * std::cos(0.37 * x * x);
  }
  return q;
}

PoissonSolver::Matrix identity(Eigen::Index n) {
  PoissonSolver::Matrix I(n, n);
  I.setIdentity();
  return I;
}

class PoissonTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { system_ = new CavitySystem(cavity_system(20)); }
  static void TearDownTestSuite() {
    delete system_;
    system_ = nullptr;
  }
  static const CavitySystem& sys() { return *system_; }
  static inline CavitySystem* system_ = nullptr;
};

using PoissonNonsingular = PoissonTest;
using PoissonSingular = PoissonTest;

TEST_F(PoissonNonsingular, MatrixShape) {
  const auto& S = sys();
  EXPECT_EQ(S.A.rows(), 21 * 21);
  EXPECT_EQ(S.A.cols(), 21 * 21);
  // A 1 = 0 (rows of L sum to zero and P maps a constant to a constant): round-off.
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(S.A.cols());
  EXPECT_LT((S.A * ones).cwiseAbs().maxCoeff(), 1e-12 * S.A.cwiseAbs().toDense().rowwise().sum().maxCoeff());
  // Not symmetric (boundary rows see their dummies, folded onto themselves and neighbours).
  const PoissonSolver::Matrix At = S.A.transpose();
  EXPECT_GT((S.A - At).norm(), 1e-3 * S.A.norm());
}

TEST_F(PoissonNonsingular, DirectAndBicgstabSolveAShiftedSystem) {
  const auto& S = sys();
  // A - I: the shift moves the zero eigenvalue to -1; |A| ~ 1e3, so cond ~ 1e3-1e4.
  const PoissonSolver::Matrix B = S.A - identity(S.A.rows());
  const Eigen::VectorXd q_exact = some_vector(B.rows());
  const Eigen::VectorXd b = B * q_exact;
  for (const auto which : {PressureSolver::direct, PressureSolver::bicgstab}) {
    SCOPED_TRACE(to_string(which));
    PoissonSolver solver(B, B, settings(which), Eigen::VectorXd());
    EXPECT_FALSE(solver.singular());
    Eigen::VectorXd q;
    const PoissonSolveStats stats = solver.solve(b, q);
    // Relative residual 1e-12 times cond <~ 1e4: error < 1e-8 (measured ~1e-14).
    EXPECT_LT((q - q_exact).norm() / q_exact.norm(), 1e-8);
    EXPECT_LT(stats.residual, 1e-11);  // measured ~3e-16
    EXPECT_EQ(stats.incompatible, 0.0);
    if (which == PressureSolver::direct) {
      EXPECT_EQ(stats.iterations, 0);
    } else {
      EXPECT_GE(stats.iterations, 1);
    }
    // A zero right-hand side short-cuts to q = 0.
    Eigen::VectorXd zero = Eigen::VectorXd::Ones(b.size());
    solver.solve(Eigen::VectorXd::Zero(b.size()), zero);
    EXPECT_EQ(zero.cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST_F(PoissonNonsingular, CgRefusesANonsymmetricMatrix) {
  // CG needs a symmetric A_s; the folded A is not one.
  const auto& S = sys();
  EXPECT_THROW(PoissonSolver(S.A, S.A, settings(PressureSolver::cg), S.weights), std::invalid_argument);
  // The couplings among unknowns alone are symmetric on a uniform lattice.
  const PoissonSolver::Matrix At = S.A_s.transpose();
  EXPECT_LT((S.A_s - At).norm(), 1e-14 * S.A_s.norm());
}

TEST_F(PoissonNonsingular, CgSolvesTheSymmetrisedSystem) {
  // On a symmetric negative-definite matrix the CG backend (which works on -A)
  // must converge: (A + A^T)/2 - I.
  const auto& S = sys();
  const PoissonSolver::Matrix At = S.A.transpose();
  const PoissonSolver::Matrix B = 0.5 * (S.A + At) - identity(S.A.rows());
  const Eigen::VectorXd q_exact = some_vector(B.rows());
  const PoissonSolverOptions s = settings(PressureSolver::cg);
  PoissonSolver solver(B, B, s, Eigen::VectorXd());
  Eigen::VectorXd q;
  const PoissonSolveStats stats = solver.solve(B * q_exact, q);
  // Relative residual 1e-12, cond ~1e4: error < 1e-8.
  EXPECT_LT((q - q_exact).norm() / q_exact.norm(), 1e-8);
  EXPECT_LT(stats.residual, 1e-11);
  EXPECT_GE(stats.iterations, 1);
  EXPECT_LT(stats.iterations, s.max_iterations);
}

TEST_F(PoissonSingular, ClosedCavityRemovesTheIncompatiblePartAndFixesTheMean) {
  const auto& S = sys();
  const Eigen::VectorXd q_star = some_vector(S.A.rows());
  const double mean_star = S.weights.dot(q_star);
  const Eigen::VectorXd Aq = S.A * q_star;
  const auto n = static_cast<double>(Aq.size());
  for (const auto which : {PressureSolver::direct, PressureSolver::bicgstab}) {
    for (const double c : {0.0, 50.0, -3.0}) {
      SCOPED_TRACE(std::string(to_string(which)) + ", c = " + std::to_string(c));
      PoissonSolver solver(S.A, S.A, settings(which), S.weights);
      EXPECT_TRUE(solver.singular());
      const Eigen::VectorXd b = Aq + Eigen::VectorXd::Constant(Aq.size(), c);
      Eigen::VectorXd q;
      const PoissonSolveStats stats = solver.solve(b, q);
      // Zero weighted mean: round-off of the shift (|q| ~ 1).
      EXPECT_NEAR(S.weights.dot(q), 0.0, 1e-13);
      // A q = b - c 1: direct ~1e-15, bicgstab ~1e-16 (tolerance 1e-12 on the pinned system).
      const Eigen::VectorXd compatible = Aq;  // = b - c 1 exactly in exact arithmetic
      EXPECT_LT((S.A * q - compatible).norm() / compatible.norm(), 1e-10);
      EXPECT_LT(stats.residual, 1e-10);
      // q = q* - mean(q*): the pinned system's cond ~1e4 times 1e-12 (measured ~1e-14).
      const Eigen::VectorXd expected = q_star - Eigen::VectorXd::Constant(q_star.size(), mean_star);
      EXPECT_LT((q - expected).norm() / expected.norm(), 1e-8);
      // The removed part y.b = c (y.1 = 1, y^T A = 0), reported as |c| sqrt(n) / |b|.
      if (c == 0.0) {
        EXPECT_LT(stats.incompatible, 1e-12);  // y.(A q*) is round-off (measured 2e-17)
      } else {
        const double expected_incompatible = std::abs(c) * std::sqrt(n) / b.norm();
        EXPECT_GT(stats.incompatible, 0.0);
        EXPECT_NEAR(stats.incompatible, expected_incompatible, 1e-10 * expected_incompatible);
      }
    }
  }
}

TEST_F(PoissonSingular, CgWithLaggedDummiesConvergesToTheDirectSolution) {
  // cg solves A_s q = b - (A - A_s) q_prev: repeated with the same b (as in a
  // steady state) it is a fixed-point iteration whose limit is the direct
  // solution of A q = b (compatible part), with zero mean.
  const auto& S = sys();
  const Eigen::VectorXd q_star = some_vector(S.A.rows());
  const Eigen::VectorXd b = S.A * q_star + Eigen::VectorXd::Constant(S.A.rows(), 50.0);
  PoissonSolver cg(S.A, S.A_s, settings(PressureSolver::cg), S.weights);
  const Eigen::VectorXd expected = q_star - Eigen::VectorXd::Constant(q_star.size(), S.weights.dot(q_star));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(b.size());
  std::vector<double> error;
  for (int sweep = 0; sweep < 600; ++sweep) {
    const PoissonSolveStats stats = cg.solve(b, q);
    EXPECT_NEAR(S.weights.dot(q), 0.0, 1e-12);
    if (sweep == 0) {
      EXPECT_GE(stats.iterations, 1);  // later ones start converged
    }
    error.push_back((q - expected).norm() / expected.norm());
  }
  std::printf("lagged cg: error after 1, 100, 600 solves: %.3e %.3e %.3e\n", error[0], error[99], error[599]);
  // The lag contracts by about 0.95 per solve (measured on a 30 x 30 cavity):
  // 600 solves reduce the error by well over 1e-6.
  EXPECT_LT(error[599], 1e-6 * error[0]);
  EXPECT_LT(error[599], 1e-6);
}

TEST(PoissonSolverSetup, RejectsBadInput) {
  const PoissonSolverOptions s = settings(PressureSolver::direct);
  PoissonSolver::Matrix rect(3, 4);
  EXPECT_THROW(PoissonSolver(rect, rect, s, Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(PoissonSolver(PoissonSolver::Matrix(0, 0), PoissonSolver::Matrix(0, 0), s, Eigen::VectorXd()), std::invalid_argument);
  EXPECT_THROW(PoissonSolver(identity(3), identity(3), s, Eigen::VectorXd::Ones(2)), std::invalid_argument);
}

// Manufactured solution p = cos(pi x) cos(pi y) on the unit cavity:
// dp/dn = 0 on the walls, lap p = -2 pi^2 p. Error of q against p - mean(p)
// (max over the fluid particles).
struct ManufacturedError {
  double max_fluid = 0, max_interior = 0, rms = 0;
};

ManufacturedError manufactured_error(int n, PressureSolver which) {
  const CavitySystem S = cavity_system(n);
  const auto m = static_cast<Eigen::Index>(S.unknowns.size());
  Eigen::VectorXd exact(m), b(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const auto a = static_cast<std::size_t>(S.unknowns[static_cast<std::size_t>(k)]);
    exact[k] = std::cos(std::numbers::pi * S.particles.x[a]) * std::cos(std::numbers::pi * S.particles.y[a]);
    b[k] = -2 * std::numbers::pi * std::numbers::pi * exact[k];
  }
  exact.array() -= S.weights.dot(exact);
  PoissonSolver solver(S.A, S.A, settings(which), S.weights);
  Eigen::VectorXd q;
  solver.solve(b, q);
  ManufacturedError e;
  for (Eigen::Index k = 0; k < m; ++k) {
    const auto a = static_cast<std::size_t>(S.unknowns[static_cast<std::size_t>(k)]);
    if (S.particles.kind[a] != ParticleKind::fluid) continue;
    const double err = std::abs(q[k] - exact[k]);
    e.max_fluid = std::max(e.max_fluid, err);
    e.rms += S.weights[k] * err * err;
    const double dx = S.particles.dx, x = S.particles.x[a], y = S.particles.y[a];
    if (std::min({x, y, 1 - x, 1 - y}) > 2.5 * dx) e.max_interior = std::max(e.max_interior, err);
  }
  e.rms = std::sqrt(e.rms);
  return e;
}

TEST(PoissonManufactured, ErrorDecreasesWithResolution) {
  const ManufacturedError e20 = manufactured_error(20, PressureSolver::direct);
  const ManufacturedError e40 = manufactured_error(40, PressureSolver::direct);
  const double order = std::log2(e20.max_fluid / e40.max_fluid);
  std::printf("manufactured Poisson, max error over fluid: n = 20: %.4e, n = 40: %.4e (order %.2f); "
              "rms: %.4e, %.4e (order %.2f); >= 3 dx inside: %.4e, %.4e\n",
              e20.max_fluid, e40.max_fluid, order, e20.rms, e40.rms, std::log2(e20.rms / e40.rms), e20.max_interior,
              e40.max_interior);
  // Measured 1.465e-1 and 8.23e-2 (order 0.83; rms order 0.88): first order, from
  // p_dummy = p_link (an O(dx^2 / h^2) = O(1) error in the wall rows), plus the
  // fixed -0.62 % Laplacian bias. Bounds ~10 % above the measurements.
  EXPECT_LT(e40.max_fluid, e20.max_fluid);
  EXPECT_LT(e20.max_fluid, 0.16);
  EXPECT_LT(e40.max_fluid, 0.09);
  EXPECT_GT(order, 0.6);
  EXPECT_LT(e40.rms, e20.rms);
  EXPECT_LT(e40.max_interior, e20.max_interior);
}

TEST(PoissonManufactured, BicgstabAgreesWithDirect) {
  const ManufacturedError direct = manufactured_error(20, PressureSolver::direct);
  const ManufacturedError krylov = manufactured_error(20, PressureSolver::bicgstab);
  // Both solve the same system to ~1e-12 relative: the errors agree far below their size (1e-1).
  EXPECT_NEAR(direct.max_fluid, krylov.max_fluid, 1e-8);
  EXPECT_NEAR(direct.rms, krylov.rms, 1e-8);
}

// ---------------------------------------------------------------------------
// Time step, dt = C_t min(0.4 h/U, 0.125 h^2/nu)

TEST(TimeStep, ViscousLimitedCavityRe100) {
  // N = 60, h = 1.2/60 = 0.02, U = 1, nu = 0.01: min(0.008, 0.005) = 0.005.
  const double h = 1.2 / 60;
  EXPECT_NEAR(eisph_time_step(0.2, h, 1.0, 0.01), 0.001, 1e-17);  // round-off: 1e-17 is ~50 ulps of 1e-3
  EXPECT_NEAR(0.125 * h * h / 0.01, 0.005, 1e-17);                 // the viscous bound is the smaller
}

TEST(TimeStep, ConvectiveLimitedCavityRe1000) {
  // nu = 0.001: 0.125 h^2/nu = 0.05 > 0.4 h/U = 0.008, so dt = 0.2 * 0.008.
  const double h = 1.2 / 60;
  EXPECT_NEAR(eisph_time_step(0.2, h, 1.0, 0.001), 0.0016, 1e-17);
  // Convective limit scales as 1/U, viscous as 1/nu.
  EXPECT_NEAR(eisph_time_step(0.2, h, 2.0, 0.001), 0.0008, 1e-17);
  EXPECT_NEAR(eisph_time_step(0.2, h, 0.01, 0.01), 0.001, 1e-17);  // U small: viscous again
}

TEST(TimeStep, RejectsInvalidArguments) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {0.0, -1.0, nan}) {
    EXPECT_THROW(eisph_time_step(bad, 0.02, 1.0, 0.01), std::invalid_argument);
    EXPECT_THROW(eisph_time_step(0.2, bad, 1.0, 0.01), std::invalid_argument);
    EXPECT_THROW(eisph_time_step(0.2, 0.02, bad, 0.01), std::invalid_argument);
    EXPECT_THROW(eisph_time_step(0.2, 0.02, 1.0, bad), std::invalid_argument);
  }
  EXPECT_NO_THROW(eisph_time_step(1.0, 0.02, 1.0, 0.01));
}

}  // namespace
}  // namespace eisph
