// A gmsh-made distribution gives the same answer as the lattice: plane
// Poiseuille flow (velocity inlet, pressure outlet, walls at rest) through a
// channel whose particles are the nodes of an unstructured triangle mesh, run
// to steady state by the whole solver (variable smoothing length, eq. 23
// volumes), against the lattice of the same spacing and the exact solution.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "case/case_config.hpp"
#include "flow_test.hpp"
#include "operators/mls_interpolation.hpp"
#include "scratch_dir.hpp"
#include "solver/eisph_solver.hpp"

namespace eisph {
namespace {

constexpr double D = 0.1, L = 0.2, U = 0.01, nu = 1e-3, dx = D / 16;  // Re = U D/nu = 1

double exact_u(double y) { return 6 * U * y * (D - y) / (D * D); }

using testing::constant;

CaseConfig common() {
  CaseConfig c;
  c.reference.velocity = U;
  c.reference.length = D;
  c.fluid.nu = nu;
  return c;
}

CaseConfig lattice_case() {
  CaseConfig c = common();
  c.geometry = testing::channel(D, L, dx).geometry;
  auto& g = c.geometry;
  g.left.kind = EndKind::inlet;
  g.left.inlet_u = exact_u;
  g.left.inlet_v = constant(0.0);
  g.right.kind = EndKind::outlet;
  return c;
}

CaseConfig mesh_case(const std::filesystem::path& geo) {
  CaseConfig c = common();
  c.mesh.file = geo.string();
  c.solver.pressure_stabilisation = mesh_default_pressure_stabilisation;  // as read_case sets it for [mesh]
  MeshBoundary lower, upper, inlet, outlet;
  lower.group = "lower";
  upper.group = "upper";
  inlet.group = "inlet";
  inlet.kind = MeshBoundaryKind::inlet;
  inlet.inlet_u = exact_u;
  inlet.inlet_v = constant(0.0);
  outlet.group = "outlet";
  outlet.kind = MeshBoundaryKind::outlet;
  c.mesh.boundaries = {lower, upper, inlet, outlet};
  return c;
}

struct Answer {
  std::vector<double> u;  // on x = L/2 at the stations
  double dpdx = 0;        // between x = L/4 and 3L/4 on the axis
  double time = 0;
};

Answer run(const CaseConfig& c, const std::vector<SamplePoint>& stations) {
  EisphSolver solver(flow_options_from(c), make_case_particles(c));
  StepResult r;
  do r = solver.step();
  while (r.steady_residual > 1e-5 && solver.state().time < 20.0 && std::isfinite(r.max_speed));
  EXPECT_LT(r.steady_residual, 1e-5) << "not steady by t = " << solver.state().time;
  Answer a;
  a.time = solver.state().time;
  const Eigen::VectorXd u = build_mls_interpolation(solver.particles(), solver.kernel(), stations) * solver.state().u;
  a.u.assign(u.data(), u.data() + u.size());
  const std::vector<SamplePoint> axis = {{0.25 * L, D / 2}, {0.75 * L, D / 2}};
  const Eigen::VectorXd p = build_mls_interpolation(solver.particles(), solver.kernel(), axis) * solver.state().p;
  a.dpdx = (p[1] - p[0]) / (0.5 * L);
  return a;
}

class MeshFlow : public testing::ScratchDirTest {};

TEST_F(MeshFlow, PoiseuilleOnAGmshMeshMatchesTheLattice) {
  std::filesystem::create_directories(dir_);
  const auto geo = dir_ / "channel.geo";
  std::ofstream(geo) << "lc = " << dx << ";\n" << R"(
Point(1) = {0, 0, 0, lc}; Point(2) = {0.2, 0, 0, lc}; Point(3) = {0.2, 0.1, 0, lc}; Point(4) = {0, 0.1, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Curve("lower") = {1}; Physical Curve("outlet") = {2}; Physical Curve("upper") = {3}; Physical Curve("inlet") = {4};
Mesh.Algorithm = 6;
)";
  std::vector<SamplePoint> stations;
  for (int k = 1; k < 16; ++k) stations.push_back({L / 2, D * k / 16});
  const Answer lattice = run(lattice_case(), stations);
  const Answer mesh = run(mesh_case(geo), stations);
  const double u_max = 1.5 * U, dpdx_exact = -12 * nu * U / (D * D);
  double lattice_error = 0, mesh_error = 0, difference = 0;
  for (std::size_t k = 0; k < stations.size(); ++k) {
    lattice_error = std::max(lattice_error, std::abs(lattice.u[k] - exact_u(stations[k].y)));
    mesh_error = std::max(mesh_error, std::abs(mesh.u[k] - exact_u(stations[k].y)));
    difference = std::max(difference, std::abs(mesh.u[k] - lattice.u[k]));
  }
  std::printf("Poiseuille, lattice: steady at t = %.2f s, max |u - exact|/u_max %.2e, dp/dx %.4e\n", lattice.time,
              lattice_error / u_max, lattice.dpdx);
  std::printf("Poiseuille, gmsh mesh: steady at t = %.2f s, max |u - exact|/u_max %.2e, dp/dx %.4e (exact %.4e); "
              "max |u_mesh - u_lattice|/u_max %.2e\n",
              mesh.time, mesh_error / u_max, mesh.dpdx, dpdx_exact, difference / u_max);
  // Bounds: the lattice is within 1 % of u_max and 2 % in dp/dx (as in
  // test_channel_flows.cpp; measured 0.26 % and 1.5 %). The mesh's particles
  // are disordered (no two rows alike), so the kernel sums carry an error the
  // lattice's symmetry cancels; measured (semi-implicit step, the mesh's
  // stabilisation 0.5): max |u_mesh - u_lattice| = 0.93 % of u_max (1.0 % from
  // the exact profile) and dp/dx 1.6 % low (explicit predictor, 0.02: 1.3 %,
  // 1.3 % and 3.3 %). Bounds: 3 % of
  // u_max from the lattice's profile (twice the measured, well below the 50 %
  // a wrong wall or inlet rule gives) and 5 % in dp/dx.
  EXPECT_LT(lattice_error / u_max, 0.01);
  EXPECT_NEAR(lattice.dpdx, dpdx_exact, 0.02 * std::abs(dpdx_exact));
  EXPECT_LT(difference / u_max, 0.03);
  EXPECT_NEAR(mesh.dpdx, dpdx_exact, 0.05 * std::abs(dpdx_exact));
}

}  // namespace
}  // namespace eisph
