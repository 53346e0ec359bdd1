// End to end: the shear-driven cavity at Re = 100 on a coarse 30 x 30
// distribution, run to steady state, against Ghia, Ghia & Shin (1982) and
// the 256 x 256 finite-volume solution of shared/reference/fv (Ghia's own
// tables are 0.5 % (u) and 3.6 % (v) off that converged solution at Re = 100).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flow_test.hpp"
#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "operators/mls_interpolation.hpp"
#include "geometry/cavity.hpp"
#include "solver/eisph_solver.hpp"

namespace {

using namespace eisph;

// A cavity case as read_case would make it from [cavity] with n particles per side.
CaseConfig cavity_case(int n) {
  CaseConfig c;
  c.cavity.n = n;
  c.geometry = cavity_channel({c.cavity.length, n, c.cavity.lid_velocity, c.cavity.dummy_layers, false});
  c.reference = {std::abs(c.cavity.lid_velocity), c.cavity.length};
  return c;
}

struct Table {
  std::vector<double> station, value;
};

// One column of a reference table in shared/reference/ (for Ghia, column 1
// is Re = 100; for the FV files, column 1 is the value).
Table read_reference(const std::string& file, int column) {
  // shared/ sits beside the checkout (as in CI); EISPH_SHARED overrides.
  const char* shared = std::getenv("EISPH_SHARED");
  const std::string root = shared ? std::string(shared) : std::string(EISPH_SOURCE_DIR) + "/../shared";
  const std::string path = root + "/reference/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Table t;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    std::vector<double> cells;
    while (std::getline(row, cell, ',')) cells.push_back(std::stod(cell));
    t.station.push_back(cells.at(0));
    t.value.push_back(cells.at(static_cast<std::size_t>(column)));
  }
  return t;
}

// Relative l2 norm of cases.md over the table's stations, for u on x = 0.5
// (vertical), v or p - p(0.5, 0.5) on y = 0.5.
enum class Profile { u_vertical, v_horizontal, p_horizontal };

double l2_error(const EisphSolver& solver, const Table& ref, Profile profile) {
  const bool vertical = profile == Profile::u_vertical;
  std::vector<SamplePoint> points;
  for (const double s : ref.station) points.push_back(vertical ? SamplePoint{0.5, s} : SamplePoint{s, 0.5});
  points.push_back({0.5, 0.5});  // the pressure reference point
  const auto& state = solver.state();
  Eigen::VectorXd sampled = build_mls_interpolation(solver.particles(), solver.kernel(), points) *
                            (profile == Profile::u_vertical ? state.u : profile == Profile::v_horizontal ? state.v : state.p);
  if (profile == Profile::p_horizontal) sampled.array() -= sampled[sampled.size() - 1];
  double diff = 0, norm = 0;
  for (std::size_t k = 0; k < ref.station.size(); ++k) {
    diff += std::pow(sampled[static_cast<Eigen::Index>(k)] - ref.value[k], 2);
    norm += ref.value[k] * ref.value[k];
  }
  return std::sqrt(diff / norm);
}

struct CavityResult {
  bool steady;
  long steps;
  double l2_u, l2_v;           // against Ghia
  double fv_u, fv_v, fv_p;     // against the FV solution
};

// The explicit predictor with eq. 22's step at C_t = courant, or (courant 0)
// the default semi-implicit step at CFL 1.
CavityResult run_cavity(ProjectionScheme scheme, DummyVelocityRule rule, double courant = 0.2) {
  CaseConfig c = cavity_case(30);
  c.fluid.nu = 0.01;  // Re = 100
  if (courant > 0) {
    eisph::testing::use_explicit_predictor(c);
    c.time.courant = courant;
  }
  c.solver.dummy_velocity = rule;
  c.solver.projection = scheme;
  EisphSolver solver(flow_options_from(c), make_case_particles(c));
  StepResult r;
  while (solver.state().time < 60.0) {
    r = solver.step();
    if (!std::isfinite(r.max_speed)) break;
    if (r.steady_residual < c.time.steady_tolerance) break;
  }
  return {r.steady_residual < c.time.steady_tolerance,
          solver.state().step,
          l2_error(solver, read_reference("ghia1982/u_vertical_centerline.csv", 1), Profile::u_vertical),
          l2_error(solver, read_reference("ghia1982/v_horizontal_centerline.csv", 1), Profile::v_horizontal),
          l2_error(solver, read_reference("fv/cavity_re100_u_vertical_centerline.csv", 1), Profile::u_vertical),
          l2_error(solver, read_reference("fv/cavity_re100_v_horizontal_centerline.csv", 1), Profile::v_horizontal),
          l2_error(solver, read_reference("fv/cavity_re100_p_horizontal_centerline.csv", 1), Profile::p_horizontal)};
}

// The default scheme: stabilised projection, quadratic wall rule, semi-implicit step.
TEST(CavityRe100, QuadraticWallRuleCutsThePressureError) {
  const CavityResult r = run_cavity(ProjectionScheme::stabilised, DummyVelocityRule::quadratic, 0.0);
  const CavityResult mirror = run_cavity(ProjectionScheme::stabilised, DummyVelocityRule::mirror, 0.0);
  ASSERT_TRUE(r.steady && mirror.steady);
  std::printf("quadratic 30 x 30: Ghia u %.4f v %.4f; FV u %.4f v %.4f p %.4f\n", r.l2_u, r.l2_v, r.fv_u, r.fv_v,
              r.fv_p);
  // Measured against FV: u 0.0146, v 0.0057, p 0.0327 (mirror: 0.0130,
  // 0.0129, 0.0351); against Ghia u 0.0142, v 0.0414. Bounds: measured plus
  // 25 %. At Re = 100 and N = 30 the lid corners dominate p's error; the
  // gain in p is at Re = 400 and 1000 (README: 0.106 -> 0.015 at N = 60).
  EXPECT_LT(r.fv_u, 0.018);
  EXPECT_LT(r.fv_v, 0.0072);
  EXPECT_LT(r.fv_p, 0.041);
  EXPECT_LT(r.l2_u, 0.018);
  EXPECT_LT(r.l2_v, 0.052);
  EXPECT_LT(r.fv_v, 0.6 * mirror.fv_v);
  EXPECT_LT(r.fv_p, mirror.fv_p);
}

// The mirror rule with the same scheme.
TEST(CavityRe100, StabilisedReachesSteadyStateCloseToGhia) {
  const CavityResult r = run_cavity(ProjectionScheme::stabilised, DummyVelocityRule::mirror, 0.0);
  ASSERT_TRUE(r.steady) << "not steady after " << r.steps << " steps";
  std::printf("stabilised 30 x 30: Ghia u %.4f v %.4f; FV u %.4f v %.4f p %.4f\n", r.l2_u, r.l2_v, r.fv_u, r.fv_v,
              r.fv_p);
  // Measured against FV: u 0.0130, v 0.0129, p 0.0351; against Ghia: u
  // 0.0126, v 0.0365 (Ghia's v is itself 3.6 % off FV). Bounds: measured
  // plus 25 %, which a broken operator or boundary rule exceeds by far.
  EXPECT_LT(r.fv_u, 0.0165);
  EXPECT_LT(r.fv_v, 0.0165);
  EXPECT_LT(r.fv_p, 0.044);
  EXPECT_LT(r.l2_u, 0.016);
  EXPECT_LT(r.l2_v, 0.046);
}

// Its steady state does not depend on the time step (explicit predictor,
// C_t = 0.2 and 0.5).
TEST(CavityRe100, StabilisedSteadyStateIndependentOfTimeStep) {
  const CavityResult fine = run_cavity(ProjectionScheme::stabilised, DummyVelocityRule::mirror, 0.2);
  const CavityResult coarse = run_cavity(ProjectionScheme::stabilised, DummyVelocityRule::mirror, 0.5);
  ASSERT_TRUE(fine.steady && coarse.steady);
  // Identical to 4 digits when measured; the steady stop (1e-5 in U^2/L per
  // step) leaves differences of order 1e-5 in the profiles.
  EXPECT_NEAR(fine.l2_u, coarse.l2_u, 2e-4);
  EXPECT_NEAR(fine.l2_v, coarse.l2_v, 2e-4);
}

// The paper's scheme (explicit predictor, non-incremental projection): the
// known hazards of design.md, asserted so that a change to them is noticed.
TEST(CavityRe100, PaperSchemeDependsOnTimeStepAndWallRule) {
  const CavityResult mirror = run_cavity(ProjectionScheme::nonincremental, DummyVelocityRule::mirror);
  ASSERT_TRUE(mirror.steady) << "not steady after " << mirror.steps << " steps";
  // Measured 0.023 (u) and 0.127 (v); bounds measured plus 25 %. Against FV
  // its pressure is 5 times further off than the stabilised scheme's.
  EXPECT_LT(mirror.l2_u, 0.029);
  EXPECT_LT(mirror.l2_v, 0.16);
  EXPECT_GT(mirror.fv_p, 3 * 0.0351);
  // The copy rule is first order at walls: about twice the error (0.052, 0.275).
  const CavityResult copy = run_cavity(ProjectionScheme::nonincremental, DummyVelocityRule::copy);
  ASSERT_TRUE(copy.steady);
  EXPECT_GT(copy.l2_u, 1.5 * mirror.l2_u);
  EXPECT_GT(copy.l2_v, 1.5 * mirror.l2_v);
  // Its steady state moves with dt: l2 v 0.127 at C_t = 0.2, 0.187 at 0.5.
  const CavityResult large_dt = run_cavity(ProjectionScheme::nonincremental, DummyVelocityRule::mirror, 0.5);
  ASSERT_TRUE(large_dt.steady);
  EXPECT_GT(large_dt.l2_v, 1.3 * mirror.l2_v);
}

// A few steps on a small cavity, cheap enough for the sanitizer build: every
// field stays finite, the walls hold their velocity, p has zero fluid mean.
TEST(CavityShort, FieldsStayFiniteAndWallsHoldTheirVelocity) {
  for (const auto scheme : {ProjectionScheme::stabilised, ProjectionScheme::nonincremental}) {
    CaseConfig c = cavity_case(12);
    c.solver.projection = scheme;
    eisph::testing::use_explicit_predictor(c);
    EisphSolver solver(flow_options_from(c), make_case_particles(c));
    for (int k = 0; k < 50; ++k) solver.step();
    const auto& s = solver.state();
    const auto& particles = solver.particles();
    ASSERT_TRUE(s.u.allFinite() && s.v.allFinite() && s.p.allFinite());
    double mean = 0, volume = 0, fluid_speed = 0;
    for (std::size_t a = 0; a < particles.size(); ++a) {
      const auto i = static_cast<Eigen::Index>(a);
      if (particles.kind[a] == ParticleKind::boundary) {
        EXPECT_EQ(s.u[i], particles.prescribed_u[a]);
        EXPECT_EQ(s.v[i], particles.prescribed_v[a]);
      }
      if (particles.kind[a] == ParticleKind::fluid) {
        mean += particles.volume[a] * s.p[i];
        fluid_speed = std::max(fluid_speed, std::hypot(s.u[i], s.v[i]));
        volume += particles.volume[a];
      }
    }
    EXPECT_NEAR(mean / volume, 0.0, 1e-10 * s.p.cwiseAbs().maxCoeff());
    // Driven by a lid at speed 1. The paper's scheme overshoots next to the
    // lid corners after the impulsive start on this coarse lattice (measured
    // 1.53 after 50 steps; the stabilised scheme 0.38);
    // a blow-up grows without bound within these steps (cf. C_t = 1).
    std::printf("scheme %d: max fluid speed after 50 steps %.3f\n", static_cast<int>(scheme), fluid_speed);
    EXPECT_LT(fluid_speed, 2.0);
  }
}

}  // namespace

namespace {

// The three pressure solvers reach the same steady state, for both schemes
// (cg lags the dummies' pressure, so its transient differs); explicit predictor.
TEST(CavityRe100, PressureSolversReachTheSameSteadyState) {
  for (const auto scheme : {ProjectionScheme::stabilised, ProjectionScheme::nonincremental}) {
    std::vector<Eigen::VectorXd> u;
    for (const auto solver_kind : {PressureSolver::direct, PressureSolver::bicgstab, PressureSolver::cg}) {
      CaseConfig c = cavity_case(16);
      c.solver.projection = scheme;
      c.solver.pressure_solver = solver_kind;
      eisph::testing::use_explicit_predictor(c);
      // The mirror rule: with the quadratic rule, the paper's projection and
      // the cg solver's lagged dummies (below) blow up on this 16 x 16 case.
      c.solver.dummy_velocity = DummyVelocityRule::mirror;
      EisphSolver solver(flow_options_from(c), make_case_particles(c));
      StepResult r;
      do {
        r = solver.step();
        ASSERT_TRUE(std::isfinite(r.max_speed) && r.max_speed < 2.0) << "scheme " << static_cast<int>(scheme)
                                                                      << ", solver " << static_cast<int>(solver_kind);
      } while (r.steady_residual > c.time.steady_tolerance && solver.state().time < 60.0);
      u.push_back(solver.state().u);
    }
    // Steady to 1e-5 U^2/L per step: the states agree to ~1e-8 (measured 2e-9 at 30 x 30).
    EXPECT_LT((u[1] - u[0]).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((u[2] - u[0]).cwiseAbs().maxCoeff(), 1e-6);
  }
}

}  // namespace
