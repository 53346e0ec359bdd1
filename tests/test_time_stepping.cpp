// The semi-implicit step and its time control: the CFL rule and the landing
// on output times, the implicit momentum system's assembly and boundary
// folding, the observed order in time of BDF2 (and of backward Euler, to show
// the test tells them apart) on two flows with exact solutions, Anderson
// acceleration on a linear fixed point, and the steady mode reaching the
// steady state time marching tends to.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Core>
#include <Eigen/QR>

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "boundary/boundary_conditions.hpp"
#include "case/case_config.hpp"
#include "flow_test.hpp"
#include "geometry/cavity.hpp"
#include "operators/mls_interpolation.hpp"
#include "operators/operator_set.hpp"
#include "solver/anderson_acceleration.hpp"
#include "solver/eisph_solver.hpp"
#include "solver/implicit_momentum.hpp"
#include "solver/time_step.hpp"

namespace eisph {
namespace {

using testing::channel;
using testing::couette_exact;

CaseConfig cavity_case(int n, double nu) {
  CaseConfig c;
  c.cavity.n = n;
  c.geometry = cavity_channel({c.cavity.length, n, c.cavity.lid_velocity, c.cavity.dummy_layers, false});
  c.reference = {1.0, 1.0};
  c.fluid.nu = nu;
  return c;
}

TEST(ConvectiveTimeStep, FollowsTheFastestParticleWithItsBounds) {
  const CaseConfig c = cavity_case(10, 0.01);  // dx = 0.1
  const ParticleSet particles = make_case_particles(c);
  const auto n = static_cast<Eigen::Index>(particles.size());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
  ConvectiveTimeStepOptions options;
  options.cfl = 2.0;
  const ConvectiveTimeStep rule(particles, 1.0, options);
  // At rest: the step of U_ref, cfl dx / U.
  EXPECT_DOUBLE_EQ(rule.next(u, v, 0.0), 2.0 * 0.1);
  // The fastest particle sets it (a dummy does not count).
  std::size_t fluid = 0, dummy = 0;
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (particles.kind[a] == ParticleKind::fluid) fluid = a;
    if (particles.kind[a] == ParticleKind::dummy) dummy = a;
  }
  u[static_cast<Eigen::Index>(fluid)] = 3.0;
  v[static_cast<Eigen::Index>(fluid)] = 4.0;  // |u| = 5
  u[static_cast<Eigen::Index>(dummy)] = 100.0;
  EXPECT_DOUBLE_EQ(rule.next(u, v, 0.0), 2.0 * 0.1 / 5.0);
  // Growth bound on the previous step, and dt_max.
  EXPECT_DOUBLE_EQ(rule.next(u, v, 0.01), 1.2 * 0.01);
  options.dt_max = 0.02;
  EXPECT_DOUBLE_EQ(ConvectiveTimeStep(particles, 1.0, options).next(u, v, 0.0), 0.02);
  // The viscous bound d dx^2 / nu.
  options.dt_max = 0;
  options.nu = 0.5;
  options.viscous_number = 0.5;
  EXPECT_DOUBLE_EQ(ConvectiveTimeStep(particles, 1.0, options).next(u, v, 0.0), 0.5 * 0.01 / 0.5);
}

TEST(LandingStep, NoSliverStepsAndAFixedStepKept) {
  EXPECT_EQ(landing_step(0.1, 1.0), 0.1);               // far from the output time
  EXPECT_DOUBLE_EQ(landing_step(0.1, 0.15), 0.075);     // between one and two steps left: half of it
  EXPECT_EQ(landing_step(0.1, 0.05), 0.05);             // less than a step left: what is left
  EXPECT_EQ(landing_step(0.1, 0.1 * (1 + 1e-12)), 0.1); // a step left to rounding: the step itself
  EXPECT_EQ(landing_step(0.1, 0.2 * (1 - 1e-12)), 0.1);
}

// The implicit system solved on the momentum particles: the full-field
// velocity it returns satisfies K u = b on every momentum particle (K = a0/dt
// I - nu L + C(w) assembled directly from the operators here), holds the
// walls' velocity and gives each dummy its rule's value.
TEST(ImplicitMomentum, SolutionSatisfiesTheFullFieldEquationAndTheBoundaryRules) {
  CaseConfig c = cavity_case(12, 0.01);
  ParticleSet particles = make_case_particles(c);
  const SphOperators ops = build_sph_operators(particles, c.kernel, PressureGradient::difference);
  const BoundaryConditions boundary(particles, DummyVelocityRule::mirror);
  MomentumSolverOptions options;
  options.tolerance = 1e-12;
  ImplicitMomentum momentum(ops.laplacian, ops.divergence(), boundary, options);
  const auto n = static_cast<Eigen::Index>(particles.size());
  // A convecting velocity with both components, boundary rules applied.
  Eigen::VectorXd wx(n), wy(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const double x = particles.x[static_cast<std::size_t>(a)], y = particles.y[static_cast<std::size_t>(a)];
    wx[a] = std::sin(std::numbers::pi * x) * std::cos(std::numbers::pi * y);
    wy[a] = -std::cos(std::numbers::pi * x) * std::sin(std::numbers::pi * y);
  }
  boundary.apply_velocity(wx, wy);
  const double diagonal = 30.0, nu = 0.01;
  momentum.assemble(diagonal, nu, wx, wy);
  Eigen::VectorXd bu(n), bv(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    bu[a] = 1.0 + particles.x[static_cast<std::size_t>(a)];
    bv[a] = particles.y[static_cast<std::size_t>(a)] * particles.y[static_cast<std::size_t>(a)];
  }
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n);
  momentum.solve(bu, bv, u, v);
  // K u by the operators themselves.
  const auto K = [&](const Eigen::VectorXd& phi) {
    return Eigen::VectorXd(diagonal * phi - nu * (ops.laplacian * phi) + ops.divergence().x * wx.cwiseProduct(phi) +
                           ops.divergence().y * wy.cwiseProduct(phi));
  };
  const Eigen::VectorXd ku = K(u), kv = K(v);
  Eigen::VectorXd u_rules = u, v_rules = v;
  boundary.apply_velocity(u_rules, v_rules);
  double worst = 0, rule_gap = 0;
  for (const int a : boundary.momentum_particles())
    worst = std::max({worst, std::abs(ku[a] - bu[a]), std::abs(kv[a] - bv[a])});
  rule_gap = std::max((u_rules - u).cwiseAbs().maxCoeff(), (v_rules - v).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-9 * bu.cwiseAbs().maxCoeff());
  EXPECT_LT(rule_gap, 1e-12);
  EXPECT_EQ(u[static_cast<Eigen::Index>(particles.size() - 1)], u_rules[static_cast<Eigen::Index>(particles.size() - 1)]);
}

// u on the line x = x0 across a channel at time t (the solver advanced to it).
std::vector<double> profile_at(EisphSolver& solver, double t, const std::vector<SamplePoint>& points) {
  while (solver.state().time < t - 1e-12) solver.step(t - solver.state().time);
  const Eigen::VectorXd u = build_mls_interpolation(solver.particles(), solver.kernel(), points) * solver.state().u;
  return {u.data(), u.data() + u.size()};
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

// Observed order from three runs at dt, dt/2, dt/4: log2 of the ratio of
// successive differences (the spatial error cancels: same particles).
double observed_order(const std::vector<std::vector<double>>& runs) {
  return std::log2(max_difference(runs[0], runs[1]) / max_difference(runs[1], runs[2]));
}

std::vector<SamplePoint> across(double x, double d, int n) {
  std::vector<SamplePoint> points;
  for (int k = 0; k < n; ++k) points.push_back({x, d * k / (n - 1)});
  return points;
}

// Start-up Couette flow (cases.md section 2) on 10 particles across the gap,
// to t = 0.5 s with dt = 0.02, 0.01, 0.005 s.
std::vector<std::vector<double>> couette_runs(TimeScheme scheme, std::vector<double>* exact_error = nullptr) {
  const double d = 0.1, U0 = 0.001, nu = 1e-3, t = 0.5;
  const auto points = across(0.05, d, 21);
  std::vector<std::vector<double>> runs;
  for (const double dt : {0.02, 0.01, 0.005}) {
    CaseConfig c = channel(d, 0.1, d / 10);
    c.geometry.upper.u = U0;
    c.geometry.left.kind = c.geometry.right.kind = EndKind::periodic;
    c.reference.velocity = U0;
    c.fluid.nu = nu;
    c.time.scheme = scheme;
    c.time.dt_max = dt;
    c.solver.momentum_tolerance = 1e-12;
    EisphSolver solver(flow_options_from(c), make_case_particles(c));
    runs.push_back(profile_at(solver, t, points));
    if (exact_error) {
      double e = 0;
      for (std::size_t k = 0; k < points.size(); ++k)
        e = std::max(e, std::abs(runs.back()[k] - couette_exact(points[k].y, t, U0, d, nu)));
      exact_error->push_back(e / U0);
    }
  }
  return runs;
}

TEST(TimeOrder, Bdf2IsSecondOrderOnCouetteStartUp) {
  std::vector<double> exact_error;
  const double bdf2 = observed_order(couette_runs(TimeScheme::bdf2, &exact_error));
  const double euler = observed_order(couette_runs(TimeScheme::euler));
  std::printf("Couette t = 0.5 s: observed order BDF2 %.2f, backward Euler %.2f; max |u - exact|/U0 %.2e %.2e %.2e\n",
              bdf2, euler, exact_error[0], exact_error[1], exact_error[2]);
  // Measured 2.06 and 1.00. Bounds: BDF2 at least 1.8 (the issue's "close to
  // 2"), Euler within 0.3 of 1.
  EXPECT_GT(bdf2, 1.8);
  EXPECT_NEAR(euler, 1.0, 0.3);
  // Against the exact series the spatial error dominates (measured 0.0054 at
  // every dt on 10 particles across; 1 % bound).
  for (const double e : exact_error) EXPECT_LT(e, 0.01);
}

// Plane Poiseuille flow started from rest by a body force F between walls at
// rest, x periodic: u(y, t) = F y (d - y) / (2 nu) - sum_{n odd} 4 F d^2 /
// (nu pi^3 n^3) sin(n pi y / d) exp(-nu n^2 pi^2 t / d^2).
double poiseuille_startup(double y, double t, double F, double d, double nu) {
  double u = F * y * (d - y) / (2 * nu);
  for (int n = 1; n < 400; n += 2) {
    const double npi = n * std::numbers::pi;
    u -= 4 * F * d * d / (nu * npi * npi * npi) * std::sin(npi * y / d) * std::exp(-nu * npi * npi * t / (d * d));
  }
  return u;
}

TEST(TimeOrder, Bdf2IsSecondOrderOnBodyForcePoiseuilleStartUp) {
  const double d = 0.1, nu = 1e-3, F = 1e-3, t = 2.0;  // u_max = F d^2 / (8 nu) = 1.25e-3
  const double u_max = F * d * d / (8 * nu);
  const auto points = across(0.05, d, 21);
  std::vector<std::vector<double>> runs;
  double exact_error = 0;
  for (const double dt : {0.1, 0.05, 0.025}) {
    CaseConfig c = channel(d, 0.1, d / 16);
    c.geometry.left.kind = c.geometry.right.kind = EndKind::periodic;
    c.reference.velocity = u_max;
    c.fluid.nu = nu;
    c.fluid.body_force = BodyForce(F, 0.0);
    c.time.dt_max = dt;
    c.time.viscous_number = 10;  // dt_max sets the step (nu dt/dx^2 = 2.6 at dt = 0.1)
    c.solver.momentum_tolerance = 1e-12;
    EisphSolver solver(flow_options_from(c), make_case_particles(c));
    runs.push_back(profile_at(solver, t, points));
    exact_error = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
      exact_error = std::max(exact_error, std::abs(runs.back()[k] - poiseuille_startup(points[k].y, t, F, d, nu)));
  }
  const double order = observed_order(runs);
  std::printf("Poiseuille start-up t = 2 s: observed order %.2f; max |u - exact|/u_max %.2e at dt = 0.025\n", order,
              exact_error / u_max);
  EXPECT_GT(order, 1.8);
  // Measured 0.36 % of u_max (order 2.09); bound 1 %.
  EXPECT_LT(exact_error / u_max, 0.01);
}

// x <- M x + c with a diagonal M of spectral radius 0.995: the plain
// iteration needs thousands of steps; Anderson with a history longer than the
// number of distinct eigenvalues (8) converges in about that many (GMRES).
TEST(AndersonAcceleration, SolvesALinearFixedPointInAboutAsManyStepsAsDistinctEigenvalues) {
  const int n = 64;
  Eigen::VectorXd m(n), c(n);
  for (int i = 0; i < n; ++i) {
    m[i] = 0.995 - 0.12 * (i % 8);
    c[i] = 1.0 + 0.01 * i;
  }
  const Eigen::VectorXd exact = c.array() / (1 - m.array());
  AndersonAcceleration anderson(20, 1.0, Eigen::VectorXd::Ones(n));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  int steps = 0;
  while ((x - exact).norm() > 1e-9 * exact.norm() && steps < 100) {
    x = anderson.next(x, m.cwiseProduct(x) + c);
    ++steps;
  }
  EXPECT_LE(steps, 12);
  // The plain iteration's error after as many steps.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < steps; ++k) y = m.cwiseProduct(y) + c;
  EXPECT_GT((y - exact).norm(), 0.5 * exact.norm());
}

// A history shorter than the iterations (depth 3, 12 iterations, so the ring
// of columns wraps four times) and beta = 1/2: each iterate equals the
// definition's, x + beta f - (dX + beta dF) gamma with gamma the weighted
// least-squares fit of f by the last three pairs (Householder QR of
// W^1/2 dF), to round-off (1e-10 of |x|: the Gram matrix's normal equations
// lose about half of the digits QR keeps, and dF's condition here is ~1e2).
// (An out-of-line ColPivHouseholderQR<MatrixXd> here once interposed
// libgmsh's own instantiation: CMakeLists.txt, -fvisibility=hidden.)
TEST(AndersonAcceleration, AWrappedHistoryGivesTheWindowedLeastSquaresIterates) {
  const int n = 40, depth = 3;
  const double beta = 0.5;
  Eigen::VectorXd m(n), c(n), w(n);
  for (int i = 0; i < n; ++i) {
    m[i] = 0.9 * std::cos(0.37 * i);
    c[i] = 1.0 + 0.05 * i;
    w[i] = i % 2 ? 1.0 : 3.0;
  }
  const auto g = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return m.cwiseProduct(x) + c; };
  AndersonAcceleration anderson(depth, beta, w);
  std::vector<Eigen::VectorXd> xs{Eigen::VectorXd::Zero(n)}, fs;
  Eigen::VectorXd x = xs[0];
  for (int k = 0; k < 12; ++k) {
    fs.push_back(g(xs.back()) - xs.back());
    const int pairs = std::min(k, depth);
    Eigen::MatrixXd dx(n, pairs), df(n, pairs);
    for (int j = 0; j < pairs; ++j) {
      const auto i = static_cast<std::size_t>(k - pairs + j);
      dx.col(j) = xs[i + 1] - xs[i];
      df.col(j) = fs[i + 1] - fs[i];
    }
    const Eigen::VectorXd root_w = w.cwiseSqrt();
    Eigen::VectorXd expected = xs.back() + beta * fs.back();
    if (pairs > 0) {
      const Eigen::VectorXd gamma =
          (root_w.asDiagonal() * df).householderQr().solve(root_w.cwiseProduct(fs.back()));
      expected -= (dx + beta * df) * gamma;
    }
    x = anderson.next(x, g(x));
    ASSERT_EQ(anderson.history(), pairs) << "iteration " << k;  // no pair dropped as ill-conditioned
    ASSERT_LE((x - expected).norm(), 1e-10 * expected.norm()) << "iteration " << k;
    xs.push_back(expected);
  }
}

// A window that stops helping is cleared. x <- R x + c with R rotating 20
// planes by angles spread over (0, pi): I - R has its eigenvalues on a circle
// through 0, where GMRES, and so Anderson with a short window, converges
// ever more slowly (|f| falls by 60 % over the first 5 iterates, by 2 % over
// the last 3 of 60: the window is cleared 16 times). The history must follow the documented rule, replayed here
// on the measured |f_k|: one pair more a step up to depth 3, the oldest
// dropped then, and cleared down to the newest pair when a full window has
// not cut |f| below 0.9 of the value at its oldest pair's iterate.
TEST(AndersonAcceleration, AFullWindowThatNoLongerReducesTheResidualIsCleared) {
  const int planes = 20, n = 2 * planes, depth = 3, iterations = 60;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < planes; ++k) {
    const double angle = std::numbers::pi * (k + 0.5) / planes;
    R.block<2, 2>(2 * k, 2 * k) << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  }
  const Eigen::VectorXd c = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  AndersonAcceleration anderson(depth, 1.0, Eigen::VectorXd::Ones(n));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  int pairs = 0, clears = 0;
  std::vector<double> window;  // |f| at the iterates of the pairs held, oldest first
  for (int k = 0; k < iterations; ++k) {
    const Eigen::VectorXd g = R * x + c;
    const double f = (g - x).norm();
    x = anderson.next(x, g);
    if (k > 0) {
      if (pairs == depth && f > 0.9 * window.front()) {
        pairs = 0;
        window.clear();
        ++clears;
      }
      if (pairs == depth) {
        --pairs;
        window.erase(window.begin());
      }
      ++pairs;
      window.push_back(f);
    }
    ASSERT_EQ(anderson.history(), pairs) << "iteration " << k << ", |f| " << f;
  }
  EXPECT_GE(clears, 1);  // the rule was exercised
  EXPECT_EQ(anderson.stalled_windows(), clears);
}

// The steady mode's answer is time marching's: the Re = 100 cavity on 30 x 30
// particles, both to a residual of 1e-8 (at 1e-5 each is within a few 1e-5 of
// its limit, and the two limits are the same equations' solution).
TEST(SteadyMode, ReachesTheStateTimeMarchingTendsTo) {
  const auto points = [] {
    std::vector<SamplePoint> p;
    for (int k = 0; k <= 40; ++k) p.push_back({0.5, k / 40.0});
    for (int k = 0; k <= 40; ++k) p.push_back({k / 40.0, 0.5});
    return p;
  }();
  std::vector<Eigen::VectorXd> answers;
  std::vector<long> steps;
  for (const TimeMode mode : {TimeMode::transient, TimeMode::steady}) {
    CaseConfig c = cavity_case(30, 0.01);
    c.time.mode = mode;
    c.time.cfl = mode == TimeMode::steady ? steady_default_cfl : transient_default_cfl;
    c.solver.momentum_tolerance = 1e-8;
    EisphSolver solver(flow_options_from(c), make_case_particles(c));
    StepResult r;
    do r = solver.step();
    while (r.steady_residual > 1e-8 && solver.state().step < 20000);
    ASSERT_LT(r.steady_residual, 1e-8) << to_string(mode);
    const SparseMatrix sample = build_mls_interpolation(solver.particles(), solver.kernel(), points);
    Eigen::VectorXd profile(2 * points.size());
    profile << sample * solver.state().u, sample * solver.state().v;
    answers.push_back(profile);
    steps.push_back(solver.state().step);
  }
  const double relative = (answers[1] - answers[0]).cwiseAbs().maxCoeff() / answers[0].cwiseAbs().maxCoeff();
  std::printf("Re = 100, 30 x 30: time marching %ld steps, steady mode %ld; max profile difference %.2e of max |u|\n",
              steps[0], steps[1], relative);
  EXPECT_LT(relative, 1e-4);
  EXPECT_LT(steps[1], steps[0] / 2);
}

}  // namespace
}  // namespace eisph

