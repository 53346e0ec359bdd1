// The PETSc pressure solvers (amg: GMRES + hypre BoomerAMG, gamg: GMRES +
// GAMG, mumps: MUMPS LU; linalg/petsc_krylov.hpp) against the sparse LU
// (direct) of PoissonSolver, on an open system (a channel with an outlet: A
// nonsingular) and a closed one (the cavity: A 1 = 0, an incompatible b),
// and a cavity run to steady state with amg against the same run with direct;
// the implicit momentum through PETSc's KSP against Eigen's BiCGSTAB.
#include "linalg/poisson_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "app/parallel_run.hpp"
#include "boundary/boundary_conditions.hpp"
#include "case/case_reader.hpp"
#include "geometry/cavity.hpp"
#include "kernel/quartic_kernel.hpp"
#include "linalg/petsc_matrix.hpp"
#include "linalg/petsc_session.hpp"
#include "linalg/row_split.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/mls_interpolation.hpp"
#include "operators/sph_operators.hpp"
#include "scratch_dir.hpp"
#include "solver/eisph_solver.hpp"

namespace eisph {
namespace {

struct System {
  PressureSystem system;
  Eigen::VectorXd b;      // rho/dt S D u of a smooth field that is not solenoidal
  Eigen::VectorXd shift;  // the compatibility direction EisphSolver sets: 1 on fluid rows, 0.3 on wall rows
};

System pressure_system(const CaseConfig& config) {
  const ParticleSet p = make_case_particles(config);
  const QuarticKernel kernel(config.kernel.h_over_dx * p.dx);
  const NeighbourPairs pairs = find_neighbour_pairs(p, kernel);
  const SparseMatrix laplacian = build_laplacian(p, pairs, config.kernel.eta_over_h);
  const VectorOperator divergence = build_divergence(p, pairs);
  const BoundaryConditions boundary(p, config.solver.dummy_velocity, config.solver.outlet_pressure, kernel.h());
  PressureSystem system = fold_pressure_system(laplacian, boundary, p);
  const auto np = static_cast<Eigen::Index>(p.size());
  Eigen::VectorXd u(np), v(np);
  for (Eigen::Index a = 0; a < np; ++a) {
    const double x = p.x[static_cast<std::size_t>(a)], y = p.y[static_cast<std::size_t>(a)];
    u[a] = std::sin(M_PI * x) * std::cos(M_PI * y) + 0.3 * x * y;
    v[a] = -std::cos(M_PI * x) * std::sin(M_PI * y) + 0.2 * x * x * y;
  }
  Eigen::VectorXd b = 1e3 * (boundary.unknown_rows() * (divergence.x * u + divergence.y * v));
  Eigen::VectorXd shift = Eigen::VectorXd::Ones(b.size());
  const auto& unknowns = boundary.unknown_particles();
  for (std::size_t k = 0; k < unknowns.size(); ++k)
    if (p.kind[static_cast<std::size_t>(unknowns[k])] != ParticleKind::fluid) shift[static_cast<Eigen::Index>(k)] = 0.3;
  return {std::move(system), std::move(b), std::move(shift)};
}

// The 1 x 1 cavity, n particles a side (closed: singular A).
CaseConfig cavity(int n) {
  CaseConfig c;
  c.geometry = cavity_channel({1.0, n, 1.0, 4, false});
  c.reference = {1.0, 1.0};
  return c;
}

// A channel 0 < y < 1, 0 < x < 2, dx = 1/n, inlet left, outlet right (nonsingular A).
CaseConfig channel(int n) {
  CaseConfig c;
  auto& g = c.geometry;
  g.dx = 1.0 / n;
  g.x_min = 0;
  g.x_max = 2;
  g.lower.shape.y_of_x = [](double) { return 0.0; };
  g.upper.shape.y_of_x = [](double) { return 1.0; };
  g.left.kind = EndKind::inlet;
  g.left.inlet_u = [](double y) { return 6 * y * (1 - y); };
  g.left.inlet_v = [](double) { return 0.0; };
  g.right.kind = EndKind::outlet;
  c.reference = {1.0, 1.0};
  return c;
}

PoissonSolverOptions options(PressureSolver kind, double tolerance = 1e-10) {
  PoissonSolverOptions o;
  o.kind = kind;
  o.tolerance = tolerance;
  return o;
}

const PressureSolver petsc_kinds[] = {PressureSolver::amg, PressureSolver::gamg, PressureSolver::mumps};

// Error bounds. The iterative solvers stop at |A q - b| <= 1e-10 |b|; the
// error is then at most cond(A) 1e-10, and cond(A) of these matrices is
// ~1e3-1e4 (dx = 1/24: ~(2/dx)^2 h^2-scaled). Measured errors (printed):
// amg, gamg ~1e-10 - 1e-9 on both systems, mumps ~1e-14. Bound: 1e-6 for the
// Krylov solvers, 1e-10 for mumps (round-off of two LUs).
double error_bound(PressureSolver kind) { return kind == PressureSolver::mumps ? 1e-10 : 1e-6; }

// PetscMatrix::Refill (the implicit momentum's values, written in place each
// step): a matrix made with zero values in the cavity's pressure pattern and
// then refilled with A's values multiplies as A does, to round-off (PETSc and
// Eigen sum a row's products in their own orders), on every rank's rows of a
// split balanced by the rows' entries; a refill that puts one value too few
// is refused, not left half-written.
TEST(PetscPressure, RefillWritesTheValuesInPlace) {
  petsc_require();
  const SparseMatrix A = pressure_system(cavity(16)).system.A;
  std::vector<double> weights(static_cast<std::size_t>(A.rows()));
  for (Eigen::Index r = 0; r < A.rows(); ++r) weights[static_cast<std::size_t>(r)] = 1.0 + static_cast<double>(A.row(r).nonZeros());
  const RowSplit split = RowSplit::balanced(weights);
  SparseMatrix zeros = A;
  std::fill(zeros.valuePtr(), zeros.valuePtr() + zeros.nonZeros(), 0.0);
  PetscMatrix matrix(zeros, split);
  {
    PetscMatrix::Refill refill(matrix);
    for (int k = A.outerIndexPtr()[split.first()]; k < A.outerIndexPtr()[split.end()]; ++k)
      refill.put(A.innerIndexPtr()[k], A.valuePtr()[k]);
    refill.finish();
  }
  Eigen::VectorXd x(A.rows());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = std::sin(0.37 * static_cast<double>(i)) + 0.1;
  PetscVector in(matrix), out(matrix);
  in.assign(x);
  ASSERT_EQ(MatMult(matrix.get(), in.get(), out.get()), 0);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(A.rows());
  out.copy_rows_to(y);
  const Eigen::VectorXd expected = A * x;
  double largest = 0;
  for (Eigen::Index r = split.first(); r < split.end(); ++r) largest = std::max(largest, std::abs(y[r] - expected[r]));
  EXPECT_LE(largest, 1e-12 * expected.cwiseAbs().maxCoeff());
  EXPECT_GT(expected.cwiseAbs().maxCoeff(), 1.0);  // not a trivial product
  PetscMatrix::Refill short_refill(matrix);
  for (int k = A.outerIndexPtr()[split.first()] + 1; k < A.outerIndexPtr()[split.end()]; ++k)
    short_refill.put(A.innerIndexPtr()[k], A.valuePtr()[k]);
  EXPECT_THROW(short_refill.finish(), std::logic_error);
}

TEST(PetscPressure, OpenChannelGivesTheDirectAnswer) {
  const System s = pressure_system(channel(24));
  ASSERT_EQ(s.system.mean_weights.size(), 0);  // the outlet makes A nonsingular
  PoissonSolver direct(s.system.A, s.system.A_s, options(PressureSolver::direct), s.system.mean_weights);
  Eigen::VectorXd q_direct;
  direct.solve(s.b, q_direct);
  for (const PressureSolver kind : petsc_kinds) {
    SCOPED_TRACE(to_string(kind));
    PoissonSolver petsc(s.system.A, s.system.A_s, options(kind), s.system.mean_weights);
    EXPECT_FALSE(petsc.singular());
    Eigen::VectorXd q;
    const PoissonSolveStats stats = petsc.solve(s.b, q);
    const double error = (q - q_direct).norm() / q_direct.norm();
    std::printf("open %s: %d iterations, residual %.2e, error %.2e\n", to_string(kind), stats.iterations,
                stats.residual, error);
    EXPECT_LT(error, error_bound(kind));
    EXPECT_LT(stats.residual, kind == PressureSolver::mumps ? 1e-12 : 1e-10);
    EXPECT_EQ(stats.incompatible, 0.0);
    if (kind == PressureSolver::mumps) {
      EXPECT_EQ(stats.iterations, 0);
    } else {
      EXPECT_GE(stats.iterations, 1);
      // Warm start from the answer: the residual is already below the tolerance.
      const PoissonSolveStats again = petsc.solve(s.b, q);
      EXPECT_EQ(again.iterations, 0);
    }
  }
}

// Closed domain: the incompatible part removed along EisphSolver's direction
// (set_compatibility_shift), zero mean; the PETSc Krylov solvers take the
// singular A with the null spaces, mumps the pinned A, direct its own path.
TEST(PetscPressure, ClosedCavityGivesTheDirectAnswer) {
  const System s = pressure_system(cavity(24));
  ASSERT_GT(s.system.mean_weights.size(), 0);
  PoissonSolver direct(s.system.A, s.system.A_s, options(PressureSolver::direct), s.system.mean_weights);
  direct.set_compatibility_shift(s.shift);
  Eigen::VectorXd q_direct;
  const PoissonSolveStats reference = direct.solve(s.b, q_direct);
  ASSERT_GT(reference.incompatible, 1e-6);  // b is incompatible: the test means something
  for (const PressureSolver kind : petsc_kinds) {
    SCOPED_TRACE(to_string(kind));
    PoissonSolver petsc(s.system.A, s.system.A_s, options(kind), s.system.mean_weights);
    EXPECT_TRUE(petsc.singular());
    petsc.set_compatibility_shift(s.shift);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(s.b.size());
    const PoissonSolveStats stats = petsc.solve(s.b, q);
    const double error = (q - q_direct).norm() / q_direct.norm();
    std::printf("closed %s: %d iterations, residual %.2e, error %.2e, incompatible %.6e vs %.6e\n", to_string(kind),
                stats.iterations, stats.residual, error, stats.incompatible, reference.incompatible);
    EXPECT_LT(error, error_bound(kind));
    EXPECT_LT(stats.residual, kind == PressureSolver::mumps ? 1e-10 : 1e-9);  // LU: round-off x cond, measured 5e-12
    // The incompatible part is y.b with y from A^T (to 1e-2 of the tolerance for amg, gamg).
    EXPECT_NEAR(stats.incompatible, reference.incompatible, 1e-8 * reference.incompatible);
    EXPECT_NEAR(s.system.mean_weights.dot(q), 0.0, 1e-12 * q.norm());
  }
}

// petsc_options reach PETSc under the -pressure_ prefix and override the
// defaults; a bad option value is an exception, not a wrong pressure.
TEST(PetscPressure, PetscOptionsOverrideTheDefaults) {
  const System s = pressure_system(channel(12));
  PoissonSolver direct(s.system.A, s.system.A_s, options(PressureSolver::direct), s.system.mean_weights);
  Eigen::VectorXd q_direct;
  direct.solve(s.b, q_direct);
  PoissonSolverOptions o = options(PressureSolver::amg);
  o.petsc_options = "-ksp_type bcgs -pc_hypre_boomeramg_strong_threshold 0.5";
  PoissonSolver bcgs(s.system.A, s.system.A_s, o, s.system.mean_weights);
  Eigen::VectorXd q;
  const PoissonSolveStats stats = bcgs.solve(s.b, q);
  EXPECT_GE(stats.iterations, 1);
  EXPECT_LT((q - q_direct).norm() / q_direct.norm(), 1e-6);
  // MUMPS through the amg kind's options: a direct solve (no iterations).
  o.petsc_options = "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps";
  PoissonSolver lu(s.system.A, s.system.A_s, o, s.system.mean_weights);
  EXPECT_EQ(lu.solve(s.b, q).iterations, 0);
  EXPECT_LT((q - q_direct).norm() / q_direct.norm(), 1e-10);
  o.petsc_options = "-pc_type no_such_preconditioner";
  EXPECT_THROW(PoissonSolver(s.system.A, s.system.A_s, o, s.system.mean_weights), std::runtime_error);
  // A misspelt option, and one of another preconditioner than the one in use,
  // are refused by name; the option spelt right is taken.
  for (const char* unused : {"-pc_hypre_boomeramg_strong_treshold 0.5", "-pc_gamg_threshold 0.1"}) {
    o.petsc_options = std::string("-ksp_type bcgs ") + unused;
    try {
      PoissonSolver refused(s.system.A, s.system.A_s, o, s.system.mean_weights);
      ADD_FAILURE() << "no exception for " << unused;
    } catch (const std::invalid_argument& e) {
      const std::string name = std::string("-pressure_") + (unused + 1);
      EXPECT_NE(std::string(e.what()).find(name.substr(0, name.find(' '))), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find("-pressure_ksp_type"), std::string::npos) << e.what();
    }
  }
}

TEST(PetscPressure, NotConvergingInMaxIterationsThrows) {
  const System s = pressure_system(channel(12));
  PoissonSolverOptions o = options(PressureSolver::amg, 1e-12);
  o.max_iterations = 1;
  o.petsc_options = "-pc_type jacobi";
  PoissonSolver solver(s.system.A, s.system.A_s, o, s.system.mean_weights);
  Eigen::VectorXd q;
  try {
    solver.solve(s.b, q);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("DIVERGED_ITS"), std::string::npos) << e.what();
  }
}

class PetscCavityRun : public eisph::testing::ScratchDirTest {};

// The Re = 100 cavity at N = 30 in the steady mode (as read_case makes it)
// with amg and with direct: the same steady state. Both stop when the steady
// residual is below 1e-5 U^2/L; amg stops at the steady mode's default
// tolerance (1e-2 of |b|, two AMG iterations a step), so the two runs take
// different paths to the same fixed point and stop at states within ~the
// steady tolerance of it. Measured (printed): 113 and 113 steps, the
// centreline profiles 1.0e-6 U apart (1.2e-6 at the old default 1e-4, 1e-7
// when amg solved to 1e-10); bound 1e-5 U.
TEST_F(PetscCavityRun, AmgReachesTheDirectSteadyState) {
  const auto file = write_file("cavity.toml", "[cavity]\nn = 30\n[fluid]\nnu = 0.01\n[time]\nmode = \"steady\"\n");
  std::vector<Eigen::VectorXd> u_line, v_line;
  std::vector<long> steps;
  for (const char* kind : {"direct", "amg"}) {
    // On several ranks (MpiRanks<N>) the run's mapping onto distributed
    // solvers, as the app makes it: direct -> mumps, bicgstab -> petsc.
    CaseConfig c = read_case(file, {std::string("solver.pressure_solver=") + kind});
    distribute_linear_solvers(c, process_count());
    EisphSolver solver(flow_options_from(c), make_case_particles(c));
    StepResult r;
    do r = solver.step();
    while (r.steady_residual > c.time.steady_tolerance && solver.state().step < 2000);
    ASSERT_LT(r.steady_residual, c.time.steady_tolerance) << kind << ": not steady";
    steps.push_back(solver.state().step);
    std::vector<SamplePoint> vertical, horizontal;
    for (int k = 0; k <= 40; ++k) {
      vertical.push_back({0.5, k / 40.0});
      horizontal.push_back({k / 40.0, 0.5});
    }
    u_line.push_back(build_mls_interpolation(solver.particles(), solver.kernel(), vertical) * solver.state().u);
    v_line.push_back(build_mls_interpolation(solver.particles(), solver.kernel(), horizontal) * solver.state().v);
  }
  const double du = (u_line[1] - u_line[0]).cwiseAbs().maxCoeff();
  const double dv = (v_line[1] - v_line[0]).cwiseAbs().maxCoeff();
  std::printf("cavity N = 30: steps direct %ld, amg %ld; max |du| %.2e, |dv| %.2e (U = 1)\n", steps[0], steps[1], du, dv);
  EXPECT_LT(du, 1e-5);
  EXPECT_LT(dv, 1e-5);
}

// The implicit momentum through PETSc's KSP (solver.momentum_solver =
// "petsc": BiCGSTAB + Jacobi on the right) against Eigen's BiCGSTAB with the
// diagonal preconditioner: the Re = 100 cavity, N = 20, transient BDF2, 30
// steps, both momentum solves to 1e-10 of their initial residual. The two
// solvers' iterates differ, their answers by the tolerance times the change
// a step makes: measured (printed) 9e-16 U, the same 356 iterations (the
// same algorithm); bound 1e-10 U. A misspelt
// momentum option is refused at the first step, naming it.
TEST_F(PetscCavityRun, MomentumThroughKspMatchesEigen) {
  // Eigen's BiCGSTAB runs on one rank only (the operators are built by rows on
  // several); the distributed momentum solve against the serial one is
  // tests/mpi_runs_match.py's (MpiRun.MatchesOneRank).
  if (process_count() > 1) GTEST_SKIP() << "Eigen's solver is serial";
  const auto file = write_file("cavity.toml", "[cavity]\nn = 20\n[fluid]\nnu = 0.01\n[solver]\nmomentum_tolerance = 1e-10\n");
  std::vector<FlowState> states;
  std::vector<long> iterations;
  for (const char* kind : {"bicgstab", "petsc"}) {
    const CaseConfig c = read_case(file, {std::string("solver.momentum_solver=") + kind});
    EisphSolver solver(flow_options_from(c), make_case_particles(c));
    long total = 0;
    for (int k = 0; k < 30; ++k) total += solver.step().momentum.iterations;
    states.push_back(solver.state());
    iterations.push_back(total);
  }
  const double du = (states[1].u - states[0].u).cwiseAbs().maxCoeff();
  const double dv = (states[1].v - states[0].v).cwiseAbs().maxCoeff();
  const double dp = (states[1].p - states[0].p).cwiseAbs().maxCoeff();
  std::printf("cavity N = 20, 30 steps: momentum iterations Eigen %ld, PETSc %ld; max |du| %.2e, |dv| %.2e, |dp| %.2e\n",
              iterations[0], iterations[1], du, dv, dp);
  EXPECT_GT(iterations[1], 30);  // the solves did iterate
  EXPECT_LT(du, 1e-10);
  EXPECT_LT(dv, 1e-10);
  EXPECT_LT(dp, 1e-10);
  const CaseConfig typo = read_case(file, {"solver.momentum_solver=petsc", "solver.momentum_petsc_options=-ksp_typo bcgs"});
  EisphSolver misspelt(flow_options_from(typo), make_case_particles(typo));
  try {
    misspelt.step();
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-momentum_ksp_typo"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace eisph
