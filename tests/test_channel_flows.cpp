// Flows with exact solutions through the whole solver: start-up Couette flow
// (periodic ends, a moving wall) and plane Poiseuille flow (velocity inlet,
// pressure outlet).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Core>

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "case/case_config.hpp"
#include "flow_test.hpp"
#include "operators/mls_interpolation.hpp"
#include "solver/eisph_solver.hpp"
#include "solver/surface_diagnostics.hpp"

namespace eisph {
namespace {

using testing::channel;
using testing::constant;
using testing::couette_exact;

std::vector<SamplePoint> across(double x, double D, int n) {
  std::vector<SamplePoint> pts;
  for (int k = 0; k < n; ++k) pts.push_back({x, D * k / (n - 1)});
  return pts;
}

TEST(ChannelFlowCouette, StartUpMatchesTheExactSeriesAtFourTimes) {
  // The case of cases.md at half its resolution across the gap (15 particles)
  // and a period of 0.1 m instead of 0.6 (the flow does not depend on x).
  const double d = 0.1, U0 = 0.001, nu = 1e-3;
  CaseConfig c = channel(d, 0.1, d / 15);
  c.geometry.upper.u = U0;
  c.geometry.left.kind = c.geometry.right.kind = EndKind::periodic;
  c.reference.velocity = U0;
  c.fluid.nu = nu;
  c.time.dt_max = 0.005;  // as cases/couette.toml: the CFL step of U0 would be dx/U0 = 6.7 s
  EisphSolver solver(flow_options_from(c), make_case_particles(c));
  const auto pts = across(0.05, d, 31);
  const SparseMatrix sample = build_mls_interpolation(solver.particles(), solver.kernel(), pts);
  for (const double t : {0.1, 0.5, 1.0, 3.0}) {
    while (solver.state().time < t - 0.5 * solver.dt()) solver.step();
    const Eigen::VectorXd u = sample * solver.state().u;
    double worst = 0;
    for (std::size_t k = 0; k < pts.size(); ++k)
      worst = std::max(worst, std::abs(u[static_cast<Eigen::Index>(k)] - couette_exact(pts[k].y, solver.state().time, U0, d, nu)));
    std::printf("Couette t = %.1f: max |u - u_exact| / U0 = %.2e\n", t, worst / U0);
    // Bound: 1 % of U0 (measured: see the printout and the closing note of issue 3).
    EXPECT_LT(worst / U0, 0.01) << "t = " << t;
    const Eigen::VectorXd v = sample * solver.state().v;
    EXPECT_LT(v.cwiseAbs().maxCoeff() / U0, 1e-6) << "t = " << t;  // no cross flow
  }
}

TEST(ChannelFlowPoiseuille, InletAndOutletGiveTheParabolaAndThePressureDrop) {
  // D = 0.1, L = 3 D, U = 0.01, nu = 1e-3 (Re = 1), dx = D/20: the developed
  // profile at the inlet, p = 0 at the outlet. Exact: the same parabola
  // everywhere and p = 12 nu U (L - x) / D^2 (rho = 1).
  const double D = 0.1, L = 0.3, U = 0.01, nu = 1e-3;
  CaseConfig c = channel(D, L, D / 20);
  c.geometry.left.kind = EndKind::inlet;
  c.geometry.left.inlet_u = [=](double y) { return 6 * U * y * (D - y) / (D * D); };
  c.geometry.left.inlet_v = constant(0.0);
  c.geometry.right.kind = EndKind::outlet;
  c.reference.velocity = U;
  c.fluid.nu = nu;
  EisphSolver solver(flow_options_from(c), make_case_particles(c));
  ASSERT_FALSE(solver.pressure_singular());
  StepResult r;
  do r = solver.step();
  while (r.steady_residual > 1e-6 && solver.state().time < 60.0);
  ASSERT_LT(r.steady_residual, 1e-6) << "not steady by t = " << solver.state().time;

  const auto mid = across(L / 2, D, 21);
  const SparseMatrix sample = build_mls_interpolation(solver.particles(), solver.kernel(), mid);
  const Eigen::VectorXd u = sample * solver.state().u;
  double worst = 0;
  for (std::size_t k = 0; k < mid.size(); ++k)
    worst = std::max(worst, std::abs(u[static_cast<Eigen::Index>(k)] - 6 * U * mid[k].y * (D - mid[k].y) / (D * D)));
  std::printf("Poiseuille: steady at t = %.2f s; max |u - exact| / u_max = %.2e\n", solver.state().time, worst / (1.5 * U));
  EXPECT_LT(worst / (1.5 * U), 0.01);  // within 1 % of u_max

  const double drop = 12 * nu * U * L / (D * D);  // p(inlet) - p(outlet)
  const std::vector<SamplePoint> axis = {{0.25 * L, D / 2}, {0.75 * L, D / 2}};
  const Eigen::VectorXd p = build_mls_interpolation(solver.particles(), solver.kernel(), axis) * solver.state().p;
  std::printf("Poiseuille: dp/dx %.4e (exact %.4e)\n", -(p[0] - p[1]) / (0.5 * L), -drop / L);
  EXPECT_NEAR((p[0] - p[1]) / (0.5 * L), drop / L, 0.02 * drop / L);  // the gradient, within 2 %
  double inlet_p = 0;
  int inlets = 0;
  for (std::size_t a = 0; a < solver.particles().size(); ++a)
    if (solver.particles().kind[a] == ParticleKind::inlet) {
      inlet_p += solver.state().p[static_cast<Eigen::Index>(a)];
      ++inlets;
    }
  std::printf("Poiseuille: inlet pressure %.4e (exact drop %.4e)\n", inlet_p / inlets, drop);
  EXPECT_NEAR(inlet_p / inlets, drop, 0.03 * drop);  // the whole drop, inlet to outlet, within 3 %

  const SurfaceDiagnostics diagnostics(solver.particles(), solver.kernel(), c.fluid.rho, nu);
  const MassBalance m = diagnostics.mass_balance(solver.state());
  // The inlet's u is scaled to the parabola's flux (geometry.left.flux = "exact";
  // the particles' trapezoid rule alone is low by (dx/D)^2).
  EXPECT_NEAR(m.inflow, U * D, 1e-9 * U * D);
  EXPECT_LT(std::abs(m.imbalance()), 5e-3);     // inflow = outflow at steady state
  // The walls' drag balances the pressure drop: 2 tau_w L = drop D, tau_w = 6 mu U / D.
  double wall_drag = 0;
  for (const auto& f : diagnostics.forces(solver.state()))
    if (f.group == "lower" || f.group == "upper") wall_drag += f.viscous_x;
  std::printf("Poiseuille: mass imbalance %.2e; wall drag %.4e (exact %.4e)\n", m.imbalance(), wall_drag, 12 * nu * U * L / D);
  EXPECT_NEAR(wall_drag, 12 * nu * U * L / D, 0.03 * 12 * nu * U * L / D);
}

}  // namespace
}  // namespace eisph
