// lisph's iterative pressure solve (linalg/krylov_pressure_solver.hpp)
// against the sparse LU of PoissonSolver on the matrix of a disordered
// cavity (the kind of particle set lisph builds each step), and one lisph
// run with either solver.
#include "linalg/krylov_pressure_solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "app/case_flow_solver.hpp"
#include "boundary/boundary_conditions.hpp"
#include "geometry/cavity.hpp"
#include "kernel/quartic_kernel.hpp"
#include "linalg/poisson_solver.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/sph_operators.hpp"
#include "solver/flow_solver.hpp"

namespace eisph {
namespace {

struct DisorderedSystem {
  ParticleSet particles;
  PressureSystem system;
  Eigen::VectorXd b;  // rho/dt S D u for an unstructured u, wall rows 0 (as lisph makes it)
};

// The n x n cavity with every fluid particle moved by up to `jitter` dx in
// x and y (fixed seed), the lisph right-hand side of a smooth velocity field
// that is not solenoidal on the disordered set.
DisorderedSystem disordered_cavity(int n, double jitter) {
  const CaseConfig config;
  CavityGeometry g;
  g.n = n;
  ParticleSet p = make_cavity(g);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> shift(-jitter * p.dx, jitter * p.dx);
  for (std::size_t a = 0; a < p.size(); ++a)
    if (p.kind[a] == ParticleKind::fluid) p.x[a] += shift(rng), p.y[a] += shift(rng);
  const QuarticKernel kernel(config.kernel.h_over_dx * p.dx);
  const NeighbourPairs pairs = find_neighbour_pairs(p, kernel);
  const SparseMatrix laplacian = build_laplacian(p, pairs, config.kernel.eta_over_h);
  const VectorOperator divergence = build_divergence(p, pairs);
  const BoundaryConditions boundary(p, config.solver.dummy_velocity);
  PressureSystem system = fold_pressure_system(laplacian, boundary, p);
  const auto np = static_cast<Eigen::Index>(p.size());
  Eigen::VectorXd u(np), v(np);
  for (Eigen::Index a = 0; a < np; ++a) {
    const double x = p.x[static_cast<std::size_t>(a)], y = p.y[static_cast<std::size_t>(a)];
    u[a] = std::sin(M_PI * x) * std::cos(M_PI * y) + 0.3 * y * y;  // a lid-like shear on top
    v[a] = -std::cos(M_PI * x) * std::sin(M_PI * y);
  }
  Eigen::VectorXd b = 1e3 * (boundary.unknown_rows() * (divergence.x * u + divergence.y * v));
  const auto& unknowns = boundary.unknown_particles();
  for (std::size_t k = 0; k < unknowns.size(); ++k)
    if (p.kind[static_cast<std::size_t>(unknowns[k])] != ParticleKind::fluid) b[static_cast<Eigen::Index>(k)] = 0.0;
  return {std::move(p), std::move(system), std::move(b)};
}

KrylovPressureOptions krylov_settings(Preconditioner pre, double tolerance) {
  KrylovPressureOptions s;
  s.preconditioner = pre;
  s.tolerance = tolerance;
  return s;
}

// One Krylov solver against the LU's answer q_lu (the checks of the two
// tests below): residual, error, the incompatible part, the zero mean, and a
// warm start from the answer.
void expect_agrees_with_lu(const DisorderedSystem& d, const KrylovPressureOptions& settings, const char* label,
                           const Eigen::VectorXd& q_lu, const PoissonSolveStats& lu_stats) {
  KrylovPressureSolver krylov(settings);
  krylov.set_matrix(d.system.A, d.system.A_s, d.system.mean_weights);
  Eigen::VectorXd q;
  const PoissonSolveStats stats = krylov.solve(d.b, q);
  const double error = (q - q_lu).norm() / q_lu.norm();
  std::printf("%s: %d iterations, residual %.1e, |q - q_LU| / |q_LU| = %.1e, incompatible %.4e (LU %.4e)\n", label,
              stats.iterations, stats.residual, error, stats.incompatible, lu_stats.incompatible);
  EXPECT_LT(stats.residual, 2e-10) << label;
  EXPECT_LT(error, 1e-7) << label;
  EXPECT_NEAR(stats.incompatible, lu_stats.incompatible, 1e-6 * lu_stats.incompatible) << label;
  EXPECT_NEAR(d.system.mean_weights.dot(q), 0.0, 1e-12 * q.cwiseAbs().maxCoeff()) << label;
  krylov.set_matrix(d.system.A, d.system.A_s, d.system.mean_weights);
  const PoissonSolveStats again = krylov.solve(d.b, q);
  EXPECT_LE(again.iterations, 4) << label << ": warm start from the answer";
  EXPECT_LT((q - q_lu).norm() / q_lu.norm(), 1e-7) << label;
}

// The matrix is not symmetric (why BiCGSTAB, not CG), and for each
// preconditioner the Krylov answer equals the LU path's (the incompatible
// part removed along 1, zero mean) to the solver tolerance. Error bound: the
// relative residual 1e-10 times the condition number of A; measured error
// ~1e-9 (printed), bound 1e-7. The incompatible part is the same (it is
// y.b / y.1 in both) to 1e-6 relative. A warm start from the answer takes at
// most 2 iterations per solve (two solves: the unit source and b).
TEST(KrylovPressure, AgreesWithTheSparseLuOnADisorderedCavityForEveryPreconditioner) {
  DisorderedSystem d = disordered_cavity(20, 0.25);
  const auto& A = d.system.A;
  const double asymmetry = (A - PoissonSolver::Matrix(A.transpose())).norm() / A.norm();
  std::printf("disordered 20 x 20 cavity: %ld unknowns, |A - A^T| / |A| = %.3f\n", static_cast<long>(A.rows()), asymmetry);
  EXPECT_GT(asymmetry, 1e-3);

  PoissonSolverOptions lu_settings;
  lu_settings.kind = PressureSolver::direct;
  PoissonSolver lu(d.system.A, d.system.A_s, lu_settings, d.system.mean_weights);
  Eigen::VectorXd q_lu;
  const PoissonSolveStats lu_stats = lu.solve(d.b, q_lu);
  ASSERT_GT(lu_stats.incompatible, 1e-8) << "the test needs an incompatible right-hand side";

  const struct {
    Preconditioner pre;
    const char* label;
  } preconditioners[] = {{Preconditioner::ic, "ic"}, {Preconditioner::ilut, "ilut"}, {Preconditioner::diagonal, "diagonal"}};
  for (const auto& [pre, label] : preconditioners) expect_agrees_with_lu(d, krylov_settings(pre, 1e-10), label, q_lu, lu_stats);
}

// The same with GMRES + BoomerAMG (lisph_pressure_solver = "amg"): the
// same pinned-row mechanism for the closed cavity, the solves by PETSc. At a
// relative residual of 1e-10 the error is bounded by it times the condition
// number of the pinned matrix (~1e3 here): measured ~1e-9 (printed), bound
// 1e-7 as for the Eigen solves; the incompatible part to 1e-6.
TEST(KrylovPressure, AmgAgreesWithTheSparseLuOnADisorderedCavity) {
  DisorderedSystem d = disordered_cavity(20, 0.25);
  PoissonSolverOptions lu_settings;
  lu_settings.kind = PressureSolver::direct;
  PoissonSolver lu(d.system.A, d.system.A_s, lu_settings, d.system.mean_weights);
  Eigen::VectorXd q_lu;
  const PoissonSolveStats lu_stats = lu.solve(d.b, q_lu);
  KrylovPressureOptions s = krylov_settings(Preconditioner::ilut, 1e-10);
  s.kind = PressureSolver::amg;
  expect_agrees_with_lu(d, s, "amg", q_lu, lu_stats);
}

// A tolerance the iteration cannot reach in max_iterations is an error, not
// a silently wrong pressure.
TEST(KrylovPressure, NotConvergingInMaxIterationsThrows) {
  DisorderedSystem d = disordered_cavity(20, 0.25);
  KrylovPressureOptions s = krylov_settings(Preconditioner::diagonal, 1e-12);
  s.max_iterations = 3;
  KrylovPressureSolver krylov(s);
  krylov.set_matrix(d.system.A, d.system.A_s, d.system.mean_weights);
  Eigen::VectorXd q;
  EXPECT_THROW(krylov.solve(d.b, q), std::runtime_error);
}

// lisph on the 20 x 20 cavity (Re = 100, C_t = 1) for 30 steps, the pressure
// by LU, by BiCGSTAB (ilut, 1e-10) and by GMRES + BoomerAMG (1e-10): the particles' positions, velocities and
// pressures agree. The runs differ only by the solves' error (~1e-9 a step)
// and what the particle motion makes of it; measured max differences are
// printed; bounds 1e-6 dx, 1e-6 U, 1e-6 of max |p|.
TEST(KrylovPressure, LisphRunsTheSameWithTheIterativeAndTheDirectSolve) {
  const auto run = [](PressureSolver which) {
    CaseConfig c;
    c.cavity.n = 20;
    c.geometry = cavity_channel({c.cavity.length, 20, c.cavity.lid_velocity, c.cavity.dummy_layers, false});
    c.reference = {1.0, 1.0};
    c.fluid.nu = 0.01;
    c.solver.method = SolverMethod::lisph;
    c.time.courant = 1.0;
    c.solver.lisph_pressure_solver = which;
    c.solver.lisph_tolerance = 1e-10;
    auto solver = make_case_flow_solver(c);
    for (int k = 0; k < 30; ++k) solver->step();
    return solver;
  };
  const auto lu = run(PressureSolver::direct);
  for (const PressureSolver which : {PressureSolver::bicgstab, PressureSolver::amg}) {
  const auto krylov = run(which);
  const ParticleSet &a = lu->particles(), &b = krylov->particles();
  double dx = 0, du = 0, dp = 0, pmax = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.kind[k] != ParticleKind::fluid) continue;
    const auto e = static_cast<Eigen::Index>(k);
    dx = std::max(dx, std::hypot(a.x[k] - b.x[k], a.y[k] - b.y[k]));
    du = std::max(du, std::hypot(lu->state().u[e] - krylov->state().u[e], lu->state().v[e] - krylov->state().v[e]));
    dp = std::max(dp, std::abs(lu->state().p[e] - krylov->state().p[e]));
    pmax = std::max(pmax, std::abs(lu->state().p[e]));
  }
  std::printf("lisph 30 steps, LU against %s: max |dx| = %.1e dx, max |du| = %.1e U, max |dp| / max |p| = %.1e\n",
              to_string(which), dx / a.dx, du, dp / pmax);
  EXPECT_LT(dx / a.dx, 1e-6);
  EXPECT_LT(du, 1e-6);
  EXPECT_LT(dp / pmax, 1e-6);
  }
}

}  // namespace
}  // namespace eisph
