// The Lagrangian comparison methods (solver.method = "lisph", "wcsph"):
// start-up Couette flow against its exact series (the physics: viscous term,
// moving wall, dummies, particles advected along x), and short runs of the
// shear-driven cavity (particle losses, incompressibility, the flow against
// the Eulerian solver on the same case).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "flow_test.hpp"
#include "app/case_flow_solver.hpp"
#include "geometry/cavity.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/sph_operators.hpp"
#include "operators/mls_interpolation.hpp"
#include "solver/flow_solver.hpp"
#include "solver/lisph_solver.hpp"
#include "solver/moving_particles.hpp"
#include "solver/wcsph_solver.hpp"

namespace eisph {
namespace {

// The cavity of side 1 with n particles per side, lid speed 1, Re = 1/nu.
CaseConfig cavity_case(int n, double nu, SolverMethod method, double courant) {
  CaseConfig c;
  c.cavity.n = n;
  c.geometry = cavity_channel({c.cavity.length, n, c.cavity.lid_velocity, c.cavity.dummy_layers, false});
  c.reference = {1.0, 1.0};
  c.fluid.nu = nu;
  c.solver.method = method;
  c.time.courant = courant;
  c.solver.sound_speed = 10.0;  // 10 U_ref, as read_case makes it by default
  c.solver.wcsph_scheme = WcsphScheme::classic;  // the tests below measure it; the TVF tests set tvf
  return c;
}

// The channel 0 < y < d, periodic in x over `period`, the upper wall moving at U0.
CaseConfig couette_case(double d, double period, double dx, double U0, double nu, SolverMethod method, double courant) {
  CaseConfig c = testing::channel(d, period, dx);
  auto& g = c.geometry;
  g.upper.u = U0;
  g.left.kind = g.right.kind = EndKind::periodic;
  c.reference = {U0, d};
  c.fluid.nu = nu;
  c.solver.method = method;
  c.time.courant = courant;
  c.solver.sound_speed = 10 * U0;
  c.solver.wcsph_scheme = WcsphScheme::classic;
  return c;
}

using testing::couette_exact;

// Sampled at the current particle positions (inactive ones left out).
Eigen::VectorXd sample(const FlowSolver& solver, const std::vector<SamplePoint>& pts, const Eigen::VectorXd& field) {
  return build_mls_interpolation(solver.particles(), solver.kernel(), pts, solver.inactive()) * field;
}

// The Lagrangian solvers' own accessors: the loss counts, and wcsph's
// density deviation (0 for lisph).
const LagrangianSolver& lagrangian(const FlowSolver& solver) { return dynamic_cast<const LagrangianSolver&>(solver); }
double density_deviation(const FlowSolver& solver) {
  const auto* wcsph = dynamic_cast<const WcsphSolver*>(&solver);
  return wcsph ? wcsph->max_density_deviation() : 0;
}

void couette_start_up(SolverMethod method, double courant, double bound, WcsphScheme scheme = WcsphScheme::classic) {
  const double d = 0.1, U0 = 0.001, nu = 1e-3;
  CaseConfig c = couette_case(d, 0.1, d / 15, U0, nu, method, courant);
  c.solver.wcsph_scheme = scheme;
  auto solver = make_case_flow_solver(c);
  std::vector<SamplePoint> pts;
  for (int k = 0; k < 31; ++k) pts.push_back({0.05, d * k / 30});
  for (const double t : {0.1, 0.5, 1.0, 3.0}) {
    while (solver->state().time < t - 0.5 * solver->dt()) solver->step();
    const Eigen::VectorXd u = sample(*solver, pts, solver->state().u);
    const Eigen::VectorXd v = sample(*solver, pts, solver->state().v);
    double worst = 0;
    for (std::size_t k = 0; k < pts.size(); ++k)
      worst = std::max(worst, std::abs(u[static_cast<Eigen::Index>(k)] - couette_exact(pts[k].y, solver->state().time, U0, d, nu)));
    std::printf("%s Couette t = %.1f (%ld steps): max |u - u_exact| / U0 = %.2e, max |v| / U0 = %.1e, max |rho/rho0 - 1| = %.1e\n",
                to_string(method), t, solver->state().step, worst / U0, v.cwiseAbs().maxCoeff() / U0,
                density_deviation(*solver));
    EXPECT_LT(worst / U0, bound) << "t = " << t;
    EXPECT_LT(v.cwiseAbs().maxCoeff() / U0, 1e-3) << "t = " << t;  // no cross flow
  }
  EXPECT_EQ(lagrangian(*solver).particle_loss().crossed_wall, 0u);
}

// EISPH's bound on this case is 1 % (tests/test_channel_flows.cpp). The
// particles move along x only, so the Lagrangian methods see the lattice
// sheared row by row; LISPH is the same discretisation (bound 1 %); WCSPH adds
// its acoustic transient (the wall starts impulsively: a wave of amplitude
// U0/c = 10 % in rho crosses the gap) and is given 2 %.
TEST(LagrangianCouette, LisphStartUpMatchesTheExactSeries) { couette_start_up(SolverMethod::lisph, 1.0, 0.01); }
TEST(LagrangianCouette, WcsphStartUpMatchesTheExactSeries) { couette_start_up(SolverMethod::wcsph, wcsph_default_courant, 0.02); }

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// u on the vertical centreline and v on the horizontal one, 9 points each.
Eigen::VectorXd centre_profiles(const FlowSolver& solver) {
  std::vector<SamplePoint> pts;
  for (int k = 1; k <= 9; ++k) pts.push_back({0.5, 0.1 * k});
  for (int k = 1; k <= 9; ++k) pts.push_back({0.1 * k, 0.5});
  const Eigen::VectorXd u = sample(solver, pts, solver.state().u), v = sample(solver, pts, solver.state().v);
  Eigen::VectorXd out(18);
  out << u.head(9), v.tail(9);
  return out;
}

// RMS over fluid particles of D u L/U, D built on the solver's current particles.
double rms_divergence(const FlowSolver& solver) {
  const auto& ps = solver.particles();
  const VectorOperator d = build_divergence(ps, find_neighbour_pairs(ps, solver.kernel()));
  const Eigen::VectorXd div = d.x * solver.state().u + d.y * solver.state().v;
  double sum = 0;
  int n = 0;
  for (std::size_t a = 0; a < ps.size(); ++a)
    if (ps.kind[a] == ParticleKind::fluid) {
      sum += div[static_cast<Eigen::Index>(a)] * div[static_cast<Eigen::Index>(a)];
      ++n;
    }
  return std::sqrt(sum / n) * solver.reference_length() / solver.reference_velocity();
}

struct CavityRun {
  std::unique_ptr<FlowSolver> solver;
  double max_density = 0, max_divergence = 0, rms_divergence = 0;
};

CavityRun run_cavity(SolverMethod method, double courant, double until,
                     ProjectionScheme lisph_projection = CaseConfig{}.solver.lisph_projection) {
  CaseConfig c = cavity_case(20, 0.01, method, courant);
  c.solver.lisph_projection = lisph_projection;
  CavityRun run{make_case_flow_solver(c)};
  while (run.solver->state().time < until - 0.5 * run.solver->dt()) {
    run.solver->step();
    run.max_density = std::max(run.max_density, density_deviation(*run.solver));
    if (auto* lisph = dynamic_cast<LisphSolver*>(run.solver.get())) {
      run.max_divergence = std::max(run.max_divergence, lisph->max_divergence());
      run.rms_divergence = std::max(run.rms_divergence, lisph->rms_divergence());
    }
  }
  return run;
}

double max_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

// LISPH, 20 x 20, Re = 100, C_t = 0.2 as the shipped cavity cases (dt =
// 4.8e-3 s): 100 steps to t = 0.48. Measured (see the printout): no particle
// lost (the first is lost at step 108, through the lid near its left corner);
// rms |D u| L/U after projection 0.31 (max 5.1, at the lid corners), EISPH's on
// the same case 0.05; centreline velocities within 0.012 U of EISPH's (0.03 U
// with Xu's shifting law, the default before the Fickian one). Bounds:
// no loss; rms divergence < 1 U/L (the approximate projection, L != D G, on a
// disordered distribution; a regression guard, 3 times the measure);
// centrelines within 0.1 U (the two runs differ by the projection scheme and
// the dt: with C_t = 1, the paper's rule for LISPH, the difference is 0.17 U
// at t = 0.96).
TEST(LagrangianCavity, LisphShortRunLosesNoParticleStaysNearlySolenoidalAndFollowsEisph) {
  const double t = 0.48;
  CavityRun lisph = run_cavity(SolverMethod::lisph, 0.2, t);
  CavityRun eisph = run_cavity(SolverMethod::eisph, 0.2, t);
  const double diff = max_difference(centre_profiles(*lisph.solver), centre_profiles(*eisph.solver));
  const double eisph_div = rms_divergence(*eisph.solver);
  std::printf("lisph cavity: %ld steps to t = %.2f, lost %zu; |D u| L/U after projection: max %.2f, rms %.3f "
              "(eisph rms %.3f); centreline max |u - u_eisph| = %.3f U\n",
              lisph.solver->state().step, t, lagrangian(*lisph.solver).particle_loss().crossed_wall, lisph.max_divergence,
              lisph.rms_divergence, eisph_div, diff);
  EXPECT_EQ(lagrangian(*lisph.solver).particle_loss().crossed_wall, 0u);
  EXPECT_LT(lisph.rms_divergence, 1.0);
  EXPECT_LT(diff, 0.1);
}

// lisph's stabilised projection (the default; tau = max(dt, 0.2 t_ref),
// here 2 dt) at C_t = 0.1, where the nonincremental one diverges on the
// 60 x 60 cavity at Re = 1000 (README): 20 x 20, Re = 100, dt = 2.4e-3 s,
// 200 steps to t = 0.48. Measured: none lost, no wall-guard push, rms
// |D u| L/U 0.23 (max 2.95), centrelines within 0.014 U of EISPH's (the
// nonincremental scheme: 0.20, 2.69, 0.010 U). Bounds those of the C_t = 0.2
// test above.
TEST(LagrangianCavity, LisphStabilisedProjectionAtASmallStepLosesNoParticleAndFollowsEisph) {
  const double t = 0.48;
  CavityRun eisph = run_cavity(SolverMethod::eisph, 0.2, t);
  CavityRun lisph = run_cavity(SolverMethod::lisph, 0.1, t, ProjectionScheme::stabilised);
  const double diff = max_difference(centre_profiles(*lisph.solver), centre_profiles(*eisph.solver));
  const ParticleLoss loss = lagrangian(*lisph.solver).particle_loss();
  std::printf("lisph stabilised C_t = 0.1: %ld steps to t = %.2f, lost %zu, pushed %zu; |D u| L/U: max %.2f, rms %.3f; "
              "centreline max |u - u_eisph| = %.3f U\n",
              lisph.solver->state().step, t, loss.crossed_wall + loss.isolated, loss.pushed_off_wall, lisph.max_divergence,
              lisph.rms_divergence, diff);
  EXPECT_EQ(loss.crossed_wall + loss.isolated, 0u);
  EXPECT_LT(lisph.rms_divergence, 1.0);
  EXPECT_LT(diff, 0.1);
}

// WCSPH, 20 x 20, Re = 100, c = 10 U, C_t = 0.5 (dt = 1.09e-3 s): 92 steps
// to t = 0.1. Measured: no particle lost (the first goes through the lid near
// its right corner at step 122); max |rho/rho0 - 1| = 0.15, not the M^2 = 1 %
// of a developed flow: the lid starts impulsively, which sends a pressure wave
// of amplitude rho c U (rho U/c = 10 % in density) from the lid corners;
// centreline velocities within 0.054 U of EISPH's. Bounds: no loss; density
// 0.2 (the acoustic transient, above); centrelines 0.1 U.
TEST(LagrangianCavity, WcsphShortRunLosesNoParticleKeepsTheDensityAndFollowsEisph) {
  const double t = 0.1;
  CavityRun wcsph = run_cavity(SolverMethod::wcsph, wcsph_default_courant, t);
  CavityRun eisph = run_cavity(SolverMethod::eisph, 0.2, t);
  const double diff = max_difference(centre_profiles(*wcsph.solver), centre_profiles(*eisph.solver));
  std::printf("wcsph cavity: %ld steps to t = %.2f, lost %zu; max |rho/rho0 - 1| %.3f (at the end %.3f); centreline "
              "max |u - u_eisph| = %.3f U\n",
              wcsph.solver->state().step, t, lagrangian(*wcsph.solver).particle_loss().crossed_wall, wcsph.max_density,
              density_deviation(*wcsph.solver), diff);
  EXPECT_EQ(lagrangian(*wcsph.solver).particle_loss().crossed_wall, 0u);
  EXPECT_LT(wcsph.max_density, 0.2);
  EXPECT_LT(diff, 0.1);
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// Longer cavity runs, past the time both Lagrangian methods used to blow up
// (t ~ 1-2 s, whatever the time step: see lisph_solver.hpp and wcsph_solver.hpp
// for the causes and the measured effect of the remedies).
struct LongRun {
  double t, centreline_diff, max_speed, max_density;
  std::size_t lost, pushed;
};

LongRun long_cavity(SolverMethod method, double courant, double t) {
  CavityRun run = run_cavity(method, courant, t);
  CavityRun eisph = run_cavity(SolverMethod::eisph, 0.2, t);
  const Eigen::VectorXd a = centre_profiles(*run.solver), b = centre_profiles(*eisph.solver);
  double speed = 0;
  const auto& ps = run.solver->particles();
  for (std::size_t k = 0; k < ps.size(); ++k)
    if (ps.kind[k] == ParticleKind::fluid && !run.solver->inactive()[k])
      speed = std::max(speed, std::hypot(run.solver->state().u[static_cast<Eigen::Index>(k)],
                                         run.solver->state().v[static_cast<Eigen::Index>(k)]));
  const LongRun r{run.solver->state().time, max_difference(a, b), speed, run.max_density,
                  lagrangian(*run.solver).particle_loss().crossed_wall, lagrangian(*run.solver).particle_loss().pushed_off_wall};
  std::printf("%s C_t = %.2g cavity to t = %.2f (%ld steps): lost %zu, pushed off a wall %zu, max |u| %.3f U, "
              "max |rho/rho0 - 1| %.3f, centreline max |u - u_eisph| = %.3f U\n",
              to_string(method), courant, r.t, run.solver->state().step, r.lost, r.pushed, r.max_speed, r.max_density,
              r.centreline_diff);
  return r;
}

// Measured (Release; the printout; default Fickian shifting, A = 4): lisph
// C_t = 1 to t = 10 s (417 steps): none lost, 771 wall-guard pushes, max |u|
// 0.77 U, centrelines within 0.036 U of EISPH's (C_t = 0.2) at the same time
// (Xu's law: no push, 0.72 U, 0.015 U). Without particle shifting this run blew
// up at step 90 (t = 2.2 s). Bounds: no loss; max |u| < 1.5 U (the lid speed
// plus margin: a blow-up passes 20 U); centrelines within 0.1 U (the short
// run's bound; 6 times the measure).
TEST(LagrangianCavityLong, LisphPaperStepRunsToTenSecondsLosesNoParticleAndFollowsEisph) {
  const LongRun r = long_cavity(SolverMethod::lisph, 1.0, 10.0);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.max_speed, 1.5);
  EXPECT_LT(r.centreline_diff, 0.1);
}

// lisph C_t = 0.2 to t = 2 s (417 steps), past the former blow-up (step 277,
// t = 1.33 s): none lost, 204 wall-guard pushes, max |u| 0.72 U, centrelines
// within 0.018 U of EISPH's, with the shift per step of C_t = 1 (dt / C_t,
// lisph_solver.hpp); with the shift A h |u| dt before it: 1592 pushes,
// 0.89 U, 0.027 U (Xu's law then: 623 pushes, 0.71 U, 0.035 U). Bounds as above.
TEST(LagrangianCavityLong, LisphSmallStepRunsPastTheFormerBlowUpLosesNoParticleAndFollowsEisph) {
  const LongRun r = long_cavity(SolverMethod::lisph, 0.2, 2.0);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.max_speed, 1.5);
  EXPECT_LT(r.centreline_diff, 0.1);
}

// wcsph C_t = 0.5 (delta-SPH 0.1, Monaghan alpha 0.05) to t = 1.5 s (1375
// steps), past the former blow-up (t = 0.75 s at this step, |rho/rho0 - 1|
// 1.25): none lost, max |rho/rho0 - 1| 0.18 (the start-up acoustic transient
// of the short test, 0.15 before the remedies), max |u| 1.41 U (a particle at
// a lid corner), centrelines within 0.18 U of EISPH's (the compressible
// transient still rings at t = 1.5; 0.072 U at t = 0.1). Bounds: no loss;
// density 0.25, max |u| 2 U (a blow-up passes 20 U), centrelines 0.25 U:
// regression guards about 1.4 times the measures.

TEST(LagrangianCavityLong, WcsphRunsPastTheFormerBlowUpLosesNoParticleAndFollowsEisph) {
  const LongRun r = long_cavity(SolverMethod::wcsph, wcsph_default_courant, 1.5);
  EXPECT_EQ(r.lost, 0u);
  EXPECT_LT(r.max_speed, 2.0);
  EXPECT_LT(r.max_density, 0.25);
  EXPECT_LT(r.centreline_diff, 0.25);
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// A fluid particle found outside the fluid region is taken out (inactive,
// u = v = p = 0), counted, and its place and the time are recorded for the
// log; one inside is left alone.
TEST(MovingParticles, ALostParticleIsCountedAndWhereItWasFoundIsRecorded) {
  ParticleSet all;
  all.dx = 0.1;
  all.add(0.5, 0.5, 0.01, ParticleKind::fluid);
  all.add(0.5, 1.2, 0.01, ParticleKind::fluid);   // through the lid
  all.add(0.5, 1.0, 0.01, ParticleKind::boundary);
  std::vector<bool> inactive(all.size(), false);
  FlowState state;
  state.u = Eigen::VectorXd::Constant(3, 1.0);
  state.v = state.u;
  state.p = state.u;
  state.time = 2.5;
  ParticleLoss loss;
  EXPECT_TRUE(std::isnan(loss.last_lost_x));
  const auto in_unit_square = [](double x, double y) { return x >= 0 && x <= 1 && y >= 0 && y <= 1; };
  EXPECT_EQ(take_out_lost_particles(all, in_unit_square, inactive, state, loss), 1u);
  EXPECT_EQ(loss.crossed_wall, 1u);
  EXPECT_EQ(inactive, (std::vector<bool>{false, true, false}));
  EXPECT_EQ(state.u[1], 0.0);
  EXPECT_EQ(state.p[1], 0.0);
  EXPECT_EQ(state.u[0], 1.0);
  EXPECT_DOUBLE_EQ(loss.last_lost_x, 0.5);
  EXPECT_DOUBLE_EQ(loss.last_lost_y, 1.2);
  EXPECT_DOUBLE_EQ(loss.last_lost_time, 2.5);
  // Already inactive: not counted again.
  EXPECT_EQ(take_out_lost_particles(all, in_unit_square, inactive, state, loss), 0u);
  EXPECT_EQ(loss.crossed_wall, 1u);
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// A fluid particle alone in a void (every particle within its support taken
// out) would give the lisph pressure matrix a zero row and column (its LU
// failed at t ~ 35 s on the 60 x 60 cavity at Re = 1000): it is taken out,
// counted as isolated, and the step goes on without it.
TEST(LagrangianCavity, LisphTakesOutAParticleAloneInAVoid) {
  const auto solver = make_case_flow_solver(cavity_case(20, 0.01, SolverMethod::lisph, 1.0));
  const ParticleSet& ps = solver->particles();
  std::size_t centre = ps.size();
  for (std::size_t a = 0; a < ps.size(); ++a)
    if (ps.kind[a] == ParticleKind::fluid && std::hypot(ps.x[a] - 0.5, ps.y[a] - 0.5) < 1e-9) centre = a;
  ASSERT_LT(centre, ps.size());
  const double support = QuarticKernel::support_factor * solver->kernel().h();
  std::vector<bool> inactive(ps.size(), false);
  std::size_t emptied = 0;
  for (std::size_t a = 0; a < ps.size(); ++a)
    if (a != centre && std::hypot(ps.x[a] - 0.5, ps.y[a] - 0.5) < support + 1e-9) inactive[a] = true, ++emptied;
  ASSERT_GT(emptied, 20u);  // the 28 or so neighbours of a lattice particle
  solver->set_placement({ps.x, ps.y, inactive, std::nullopt});
  ASSERT_NO_THROW(solver->step());
  const ParticleLoss loss = lagrangian(*solver).particle_loss();
  EXPECT_EQ(loss.isolated, 1u);
  EXPECT_TRUE(solver->inactive()[centre]);
  EXPECT_DOUBLE_EQ(loss.last_lost_x, 0.5);
  EXPECT_EQ(solver->state().step, 1);
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// Both shifting laws on a lattice with one particle missing: a particle of a
// complete lattice neighbourhood does not move (the sums cancel by symmetry),
// the neighbours of the hole move into it (along -x for the one on its +x
// side), and a uniform velocity is carried unchanged (its gradient is zero).
void check_shifting_fills_a_hole(Shifting law) {
  const double dx = 0.1;
  ParticleSet all;
  all.dx = dx;
  for (int j = 0; j < 21; ++j)
    for (int i = 0; i < 21; ++i)
      if (!(i == 10 && j == 10)) all.add(i * dx, j * dx, dx * dx, ParticleKind::fluid);
  const ActiveSet active = active_particles(all, std::vector<bool>(all.size(), false));
  // h = 1.3 dx: no lattice neighbour sits exactly on the support 2.5 h, where
  // Xu's law (no kernel weight) would see round-off decide membership.
  const NeighbourPairs pairs = find_neighbour_pairs(active.particles, 1.3);
  const auto n = static_cast<Eigen::Index>(all.size());
  Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 1.0), v = Eigen::VectorXd::Zero(n);
  ParticleSet moved = all;
  shift_particles(active.particles, pairs, active, law, 1.0, 0.01, u, v, moved);
  const auto at = [&](double x, double y) {
    for (std::size_t a = 0; a < all.size(); ++a)
      if (std::hypot(all.x[a] - x, all.y[a] - y) < 1e-9) return a;
    return all.size();
  };
  const std::size_t right = at(1.1, 1.0), far = at(0.5, 0.5);
  ASSERT_LT(right, all.size());
  ASSERT_LT(far, all.size());
  EXPECT_LT(moved.x[right] - all.x[right], -1e-6) << "the hole's right neighbour moves into it";
  EXPECT_NEAR(moved.y[right], all.y[right], 1e-12);
  EXPECT_NEAR(moved.x[far], all.x[far], 1e-12);
  EXPECT_NEAR(moved.y[far], all.y[far], 1e-12);
  EXPECT_NEAR((u.array() - 1.0).abs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(MovingParticles, XuShiftingMovesParticlesIntoAHole) { check_shifting_fills_a_hole({0.04, 0.0, 1.3}); }
TEST(MovingParticles, FickianShiftingMovesParticlesIntoAHole) { check_shifting_fills_a_hole({0.0, 4.0, 1.3}); }

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// The transport-velocity formulation (solver.wcsph_scheme = "tvf", the
// default; Adami, Hu & Adams 2013, walls of Adami et al. 2012), wcsph_solver.hpp.
// Couette start-up: the bound of classic wcsph (2 %: the acoustic transient of
// the impulsive start); measured max |u - u_exact| / U0 = 5.3e-3, 2.2e-3,
// 1.9e-3, 1.0e-3 at t = 0.1, 0.5, 1, 3 s (Adami's ghost velocity instead of
// the mirror rule: 0.15, 0.083, 0.060, 0.036, which the bound rejects).
TEST(LagrangianCouette, TvfStartUpMatchesTheExactSeries) {
  couette_start_up(SolverMethod::wcsph, wcsph_default_courant, 0.02, WcsphScheme::tvf);
}

// TVF on the 20 x 20 cavity at Re = 100 to t = 2 s (C_t = 0.5, 1833 steps):
// measured none lost, 1 wall-guard push, max |rho/rho0 - 1| 0.034 (the
// start-up wave) and 0.013 at the end (c = 10 U: M^2 = 1 %), centreline
// velocities within 0.074 U of EISPH's (C_t = 0.2) at the same time (the
// compressible transient). Bounds: no loss; density at the end 0.05 (M^2
// plus the wave's remnant); centrelines 0.1 U (1.35 times the measure;
// classic wcsph's long-run bound is 0.25 U).
TEST(LagrangianCavityLong, TvfRunsTheCavityLosesNoParticleAndFollowsEisph) {
  CaseConfig c = cavity_case(20, 0.01, SolverMethod::wcsph, wcsph_default_courant);
  c.solver.wcsph_scheme = WcsphScheme::tvf;
  CavityRun run{make_case_flow_solver(c)};
  const double t = 2.0;
  double early_density = 0;
  while (run.solver->state().time < t - 0.5 * run.solver->dt()) {
    run.solver->step();
    run.max_density = std::max(run.max_density, density_deviation(*run.solver));
    if (run.solver->state().time < 0.2) early_density = run.max_density;
  }
  CavityRun eisph = run_cavity(SolverMethod::eisph, 0.2, t);
  const double diff = max_difference(centre_profiles(*run.solver), centre_profiles(*eisph.solver));
  const ParticleLoss loss = lagrangian(*run.solver).particle_loss();
  std::printf("tvf cavity 20 x 20 Re = 100 to t = %.2f (%ld steps): lost %zu, pushed off a wall %zu, max |rho/rho0 - 1| "
              "%.3f (t < 0.2 s: %.3f; at the end %.4f), centreline max |u - u_eisph| = %.3f U\n",
              run.solver->state().time, run.solver->state().step, loss.crossed_wall + loss.isolated, loss.pushed_off_wall,
              run.max_density, early_density, density_deviation(*run.solver), diff);
  EXPECT_EQ(loss.crossed_wall + loss.isolated, 0u);
  EXPECT_LT(density_deviation(*run.solver), 0.05);
  EXPECT_LT(diff, 0.1);
}

}  // namespace
}  // namespace eisph

namespace eisph {
namespace {

// The EDAC scheme (solver.wcsph_scheme = "edac"; Ramachandran & Puri 2019,
// wcsph_solver.hpp): the transport-velocity formulation with the pressure of
// the EDAC equation. Couette start-up: the bound of the other schemes (2 %:
// the acoustic transient of the impulsive start); measured max |u - u_exact| / U0
// = 7.0e-3, 1.0e-3, 1.2e-3, 8.7e-4 at t = 0.1, 0.5, 1, 3 s (tvf: 5.3e-3, 2.2e-3,
// 1.9e-3, 1.0e-3).
TEST(LagrangianCouette, EdacStartUpMatchesTheExactSeries) {
  couette_start_up(SolverMethod::wcsph, wcsph_default_courant, 0.02, WcsphScheme::edac);
}

}  // namespace
}  // namespace eisph
