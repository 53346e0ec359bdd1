// Tests of the vortex-shedding start-up perturbation and its case keys: a
// body's angular_velocity = omega(t) (case reader: parsing and bad input),
// the wall velocities it sets (boundary conditions and solver), its lift on
// a short coarse run (sign and mirror antisymmetry), output.forces_every and
// the "shedding" entry of summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "app/run_case.hpp"
#include "boundary/boundary_conditions.hpp"
#include "case/case_reader.hpp"
#include "case_file_test.hpp"
#include "solver/eisph_solver.hpp"
#include "solver/surface_diagnostics.hpp"

namespace eisph {
namespace {

using testing::replaced;

// The shedding channel (cases/cylinder/shedding_re100.toml) at dx = 0.02:
// 10 D x 5 D, D = 0.1, Re_D = 100, spin "SPIN", end time END. The mirror wall
// rule: with 5 particles across the body the quadratic rule's second points
// reach two radii out and the spin's lift at t = 0.5 s comes out +0.10; at
// dx = 0.01 both rules give the Magnus sign (Cl -0.57 mirror, -0.41 quadratic).
constexpr const char* coarse = R"toml([geometry]
dx = 0.02
x_max = 1.0
[geometry.lower]
y = 0
[geometry.upper]
y = 0.5
[geometry.left]
type = "inlet"
u = 0.2
[geometry.right]
type = "outlet"
[[geometry.body]]
name = "cylinder"
center = [0.15, 0.25]
radius = 0.05
angular_velocity = SPIN
[reference]
velocity = 0.2
length = 0.1
[fluid]
nu = 2e-4
[time]
mode = "transient"
end = END
steady_tolerance = 0
[solver]
dummy_velocity = "mirror"
[output]
log_every = 1000
)toml";

std::string coarse_case(const std::string& spin, const std::string& end = "2.0") {
  return replaced(replaced(coarse, "SPIN", spin), "END", end);
}

using ShedCase = testing::CaseFileTest;

TEST_F(ShedCase, ShippedCaseReads) {
  const CaseConfig c = read_case(std::filesystem::path(EISPH_SOURCE_DIR) / "cases/cylinder/shedding_re100.toml");
  ASSERT_EQ(c.geometry.bodies.size(), 1u);
  const CircleBody& body = c.geometry.bodies[0];
  ASSERT_TRUE(body.spins());
  EXPECT_EQ(body.angular_velocity(1.0), 0.0);
  EXPECT_NEAR(body.angular_velocity(3.0), 2.0, 1e-12);  // the peak, omega R = U/2
  EXPECT_EQ(body.angular_velocity(4.5), 0.0);
  EXPECT_EQ(c.time.mode, TimeMode::transient);
  EXPECT_NEAR(c.reference.velocity * c.reference.length / c.fluid.nu, 100.0, 1e-9);
  EXPECT_EQ(c.output.forces_every, 1);
}

TEST_F(ShedCase, AngularVelocityAndForcesEvery) {
  CaseConfig c = read_case(write_case(coarse_case("\"t < 1 ? 3*t : 0\"")));
  ASSERT_TRUE(c.geometry.bodies[0].spins());
  EXPECT_DOUBLE_EQ(c.geometry.bodies[0].angular_velocity(0.5), 1.5);
  EXPECT_EQ(c.output.forces_every, 1000);  // not in the file: log_every
  c = read_case(write_case(coarse_case("-1.5")), {"output.forces_every=7"});
  EXPECT_DOUBLE_EQ(c.geometry.bodies[0].angular_velocity(10.0), -1.5);  // a number: a constant spin
  EXPECT_EQ(c.output.forces_every, 7);
  c = read_case(write_case(coarse_case("\"0\"")));
  EXPECT_FALSE(c.geometry.bodies[0].spins());  // zero throughout: no spin
  c = read_case(write_case(replaced(coarse_case("0"), "angular_velocity = 0\n", "")));
  EXPECT_FALSE(c.geometry.bodies[0].spins());
  // A constant spin is a steady problem.
  c = read_case(write_case(coarse_case("2")), {"time.mode=steady", "time.steady_tolerance=1e-5"});
  EXPECT_TRUE(c.geometry.bodies[0].spins());
}

TEST_F(ShedCase, BadAngularVelocityIsOneLineNamingTheKey) {
  const std::string key = "geometry.body[1].angular_velocity";
  const auto piece = "angular_velocity =";
  expect_error(coarse_case("\"2*sin(pi*x)\""), piece, key, "a valid expression in t");
  expect_error(coarse_case("\"2*sin(pi*\""), piece, key, "a valid expression in t");
  expect_error(coarse_case("true"), piece, key, "an expression in t");
  expect_error(coarse_case("\"sqrt(1 - t)\""), piece, key, "must be finite over [0, time.end = 2]");
  expect_error(coarse_case("\"1000*t\""), piece, key, "above output.blowup_factor x U_ref = 4 m/s");
  expect_error(coarse_case("\"sin(t)\""), piece, key, "depends on t", {"time.mode=steady", "time.steady_tolerance=1e-5"});
  expect_error(coarse_case("1"), piece, key, "implemented for solver.method = \"eisph\" only",
               {"solver.method=lisph"});
  expect_error(replaced(coarse_case("1"), "log_every = 1000", "log_every = 1000\nforces_every = 0"), "forces_every = 0",
               "output.forces_every", ">= 1");
}

// set_prescribed_velocity changes what the wall particles hold and what the
// dummies take from them: u = E u_M + g must still equal apply_velocity.
TEST_F(ShedCase, PrescribedVelocityChangeReachesDummiesAndOffsets) {
  const CaseConfig c = read_case(write_case(coarse_case("0")));
  EisphSolver solver(flow_options_from(c), make_case_particles(c));
  const ParticleSet& p = solver.particles();
  BoundaryConditions bc(p, DummyVelocityRule::mirror, OutletPressure::extrapolate);
  std::vector<int> wall;
  std::vector<double> u, v;
  for (std::size_t a = 0; a < p.size(); ++a)
    if (p.kind[a] == ParticleKind::boundary && p.group_names[static_cast<std::size_t>(p.group[a])] == "cylinder") {
      wall.push_back(static_cast<int>(a));
      u.push_back(0.3 * p.y[a]);
      v.push_back(-0.7 * p.x[a]);
    }
  ASSERT_GT(wall.size(), 10u);
  bc.set_prescribed_velocity(wall, u, v);
  EXPECT_EQ(bc.prescribed_velocity(wall[3]).first, u[3]);
  EXPECT_EQ(bc.prescribed_velocity(wall[3]).second, v[3]);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(-1, 1);
  const auto& momentum = bc.momentum_particles();
  Eigen::VectorXd um(static_cast<Eigen::Index>(momentum.size())), vm(um.size());
  for (Eigen::Index i = 0; i < um.size(); ++i) {
    um[i] = r(rng);
    vm[i] = r(rng);
  }
  Eigen::VectorXd uf = bc.velocity_prolongation() * um + bc.velocity_offset_u();
  Eigen::VectorXd vf = bc.velocity_prolongation() * vm + bc.velocity_offset_v();
  Eigen::VectorXd ua = uf, va = vf;
  bc.apply_velocity(ua, va);  // the rules on the same momentum values
  EXPECT_LT((ua - uf).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((va - vf).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(ua[wall[5]], u[5]);
  // Only wall and inlet particles hold a velocity.
  int fluid = 0;
  while (p.kind[static_cast<std::size_t>(fluid)] != ParticleKind::fluid) ++fluid;
  EXPECT_THROW(bc.set_prescribed_velocity({fluid}, {1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(bc.prescribed_velocity(fluid), std::invalid_argument);
}

struct ShortRun {
  std::vector<double> t, cd, cl;
  double max_wall_error = 0;  // max |u_wall - (omega x r)| over the steps
  double max_wall_speed_after = 0;
};

// dx = 0.02 (2,022 particles), CFL 1: dt from 0.1 s down to ~0.05 s as the flow
// speeds up round the cylinder, about 50 steps to t = 2.5 s.
ShortRun short_run(const CaseConfig& c) {
  EisphSolver solver(flow_options_from(c), make_case_particles(c));
  const ParticleSet& p = solver.particles();
  const SurfaceDiagnostics diagnostics(p, solver.kernel(), c.fluid.rho, c.fluid.nu);
  const CircleBody& body = c.geometry.bodies[0];
  const double dynamic = 0.5 * c.fluid.rho * c.reference.velocity * c.reference.velocity * c.reference.length;
  ShortRun run;
  while (solver.state().time < c.time.end - 1e-9) {
    solver.step(c.time.end - solver.state().time);
    const FlowState& s = solver.state();
    const double omega = body.spins() ? body.angular_velocity(s.time) : 0.0;
    for (std::size_t a = 0; a < p.size(); ++a) {
      if (p.kind[a] != ParticleKind::boundary || p.group_names[static_cast<std::size_t>(p.group[a])] != "cylinder") continue;
      const auto i = static_cast<Eigen::Index>(a);
      run.max_wall_error = std::max(run.max_wall_error, std::hypot(s.u[i] + omega * (p.y[a] - body.y),
                                                                   s.v[i] - omega * (p.x[a] - body.x)));
      if (s.time > 1.0 + 1e-9) run.max_wall_speed_after = std::max(run.max_wall_speed_after, std::hypot(s.u[i], s.v[i]));
    }
    for (const SurfaceForce& f : diagnostics.forces(s))
      if (f.group == "cylinder") {
        run.t.push_back(s.time);
        run.cd.push_back(f.x() / dynamic);
        run.cl.push_back(f.y() / dynamic);
      }
  }
  return run;
}

// One spin pulse, omega = +-4 sin(pi t) for t < 1 s (surface speed up to U),
// then at rest to t = 2.5 s.
// - The cylinder's wall particles hold omega x r at every step's new time.
// - Without a spin the discretisation is mirror-symmetric about y = 2.5 D
//   (the lattice, the cylinder's particles from theta = pi in equal steps),
//   so Cl stays at round-off level.
// - A counter-clockwise spin in a flow to +x gives a downward lift
//   (Kutta-Joukowski, L = -rho U Gamma): Cl < 0. Potential flow would give
//   |Cl| = 2 Gamma/(U D) = 4 pi R^2 omega/(U D) = 1.6 omega; a viscous flow
//   starting from rest much less, so only |Cl| > 0.05 is asked.
// - Mirror symmetry: the opposite spin gives exactly the opposite lift and
//   the same drag, to round-off amplified over the ~50 steps (1e-6 relative).
// - After the pulse Cl stays nonzero (the wake keeps the asymmetry).
TEST_F(ShedCase, SpinPulseGivesAntisymmetricLift) {
  const std::string pulse = "\"t < 1 ? 4*sin(pi*t) : 0\"";
  const ShortRun plus = short_run(read_case(write_case(coarse_case(pulse, "2.5"))));
  const ShortRun minus = short_run(read_case(write_case(coarse_case(replaced(pulse, "4*", "-4*"), "2.5"))));
  const ShortRun rest = short_run(read_case(write_case(coarse_case("0", "2.5"))));
  ASSERT_EQ(plus.t.size(), minus.t.size());
  ASSERT_GE(plus.t.size(), 20u);
  EXPECT_LT(plus.max_wall_error, 1e-14);
  EXPECT_LT(minus.max_wall_error, 1e-14);
  EXPECT_EQ(plus.max_wall_speed_after, 0.0);
  double cl_peak = 0, cl_rest = 0, antisymmetry = 0, drag = 0;
  for (const double cl : rest.cl) cl_rest = std::max(cl_rest, std::abs(cl));  // its own steps: dt follows the flow
  for (std::size_t k = 0; k < plus.t.size(); ++k) {
    cl_peak = std::max(cl_peak, std::abs(plus.cl[k]));
    antisymmetry = std::max(antisymmetry, std::abs(plus.cl[k] + minus.cl[k]));
    drag = std::max(drag, std::abs(plus.cd[k] - minus.cd[k]) / std::abs(plus.cd[k]));
  }
  EXPECT_GT(cl_peak, 0.05);
  EXPECT_LT(cl_rest, 1e-8);
  EXPECT_LT(antisymmetry, 1e-6 * cl_peak);
  EXPECT_LT(drag, 1e-6);
  // Downward lift during the counter-clockwise spin (t = 0.5 s, the peak of omega).
  std::size_t mid = 0;
  while (plus.t[mid] < 0.5 - 1e-9) ++mid;
  EXPECT_LT(plus.cl[mid], -0.05);
  EXPECT_GT(std::abs(plus.cl.back()), 1e3 * cl_rest);  // the asymmetry outlives the pulse
}

// run_case writes Cd and Cl every forces_every steps and a "shedding" entry:
// 2.5 s is far too short for shedding, so it must say none was found.
TEST_F(ShedCase, SummaryReportsNoSheddingOnAShortRun) {
  const CaseConfig c = read_case(write_case(coarse_case("\"t < 1 ? 4*sin(pi*t) : 0\"", "2.5")), {"output.forces_every=1"});
  ASSERT_EQ(run_case(c, dir_ / "out"), run_ok);
  std::ifstream in(dir_ / "out" / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  ASSERT_TRUE(summary.contains("shedding"));
  const auto& shed = summary["shedding"]["cylinder"];
  EXPECT_FALSE(shed["periodic"].get<bool>());
  EXPECT_NE(shed["message"].get<std::string>().find("no "), std::string::npos);
  EXPECT_EQ(shed["samples"].get<int>(), summary["steps"].get<int>() + 1);  // every step and t = 0
  std::ifstream forces(dir_ / "out" / "forces.csv");
  int cylinder_rows = 0;
  for (std::string line; std::getline(forces, line);) cylinder_rows += line.find(",cylinder,") != std::string::npos;
  // t = 0, every step, and the final state's row that every run ends with.
  EXPECT_EQ(cylinder_rows, summary["steps"].get<int>() + 2);
}

}  // namespace
}  // namespace eisph
