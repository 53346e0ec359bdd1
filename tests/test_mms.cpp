// The manufactured steady solution in the closed unit box (validation/mms.py):
// on two coarse lattices (cases/mms/lattice_n20.toml at dx = 1/10, 1/20) the
// shipped scheme's errors stay below their measured values plus a margin, so
// that a regression of the scheme at walls shows (it is first order in p;
// README, "Manufactured solutions"); the consistent set's observed orders on
// the lattice (N = 20, 40) and on gmsh meshes (cases/mms/mesh_n20.toml,
// mesh_n40.toml) are asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "case/case_reader.hpp"
#include "solver/eisph_solver.hpp"

namespace eisph {
namespace {

using std::numbers::pi;

struct MmsErrors {
  double l2[3], max[3];  // u, v, p
  long steps;
  double residual;
};

// Runs the case at dx = 1/n to its steady state and measures the errors over
// the fluid particles as validation/mms.py does: volume-weighted relative l2,
// max |f - f_exact| / max |f_exact|, p and p_exact minus their volume-weighted means.
// kind "lattice": lattice_n20.toml at geometry.dx = 1/n; "mesh": mesh_n<n>.toml.
MmsErrors run_mms(int n, const std::vector<std::string>& extra = {}, const std::string& kind = "lattice") {
  const std::filesystem::path cases = std::filesystem::path(EISPH_SOURCE_DIR) / "cases" / "mms";
  const bool mesh = kind == "mesh";
  const std::filesystem::path file = mesh ? cases / ("mesh_n" + std::to_string(n) + ".toml") : cases / "lattice_n20.toml";
  std::vector<std::string> overrides;
  if (!mesh) overrides.push_back("geometry.dx=" + std::to_string(1.0 / n));
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseConfig config = read_case(file, overrides);
  EisphSolver solver(flow_options_from(config), make_case_particles(config));
  MmsErrors e{};
  e.residual = 1;
  while (e.steps < config.time.max_steps && e.residual >= config.time.steady_tolerance) {
    e.residual = solver.step().steady_residual;
    ++e.steps;
  }
  const ParticleSet& P = solver.particles();
  const FlowState& s = solver.state();
  std::vector<std::size_t> fluid;
  for (std::size_t a = 0; a < P.size(); ++a)
    if (P.kind[a] == ParticleKind::fluid) fluid.push_back(a);
  std::vector<double> got[3], want[3];
  double volume = 0, mean_got = 0, mean_want = 0;
  for (const std::size_t a : fluid) {
    const double x = P.x[a], y = P.y[a];
    const auto i = static_cast<Eigen::Index>(a);
    got[0].push_back(s.u[i]);
    got[1].push_back(s.v[i]);
    got[2].push_back(s.p[i]);
    want[0].push_back(std::pow(std::sin(pi * x), 2) * std::sin(2 * pi * y));
    want[1].push_back(-std::sin(2 * pi * x) * std::pow(std::sin(pi * y), 2));
    want[2].push_back(std::sin(pi * x) * std::sin(pi * y));
    volume += P.volume[a];
    mean_got += P.volume[a] * s.p[i];
    mean_want += P.volume[a] * want[2].back();
  }
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    got[2][k] -= mean_got / volume;
    want[2][k] -= mean_want / volume;
  }
  for (int f = 0; f < 3; ++f) {
    double num = 0, den = 0, worst = 0, scale = 0;
    for (std::size_t k = 0; k < fluid.size(); ++k) {
      const double V = P.volume[fluid[k]], d = got[f][k] - want[f][k];
      num += V * d * d;
      den += V * want[f][k] * want[f][k];
      worst = std::max(worst, std::abs(d));
      scale = std::max(scale, std::abs(want[f][k]));
    }
    e.l2[f] = std::sqrt(num / den);
    e.max[f] = worst / scale;
  }
  std::printf("MMS %s N = %d: %ld steps, residual %.1e; l2 u %.4e v %.4e p %.4e; max u %.4e v %.4e p %.4e\n", kind.c_str(), n,
              e.steps, e.residual, e.l2[0], e.l2[1], e.l2[2], e.max[0], e.max[1], e.max[2]);
  return e;
}

// The shipped scheme's errors as measured when this test was written (the
// stabilised projection, mirror dummies, L p = 0 on wall rows; N = 10 in
// 253 steady steps, N = 20 in 151), with a margin of 25 %: a change that
// makes any of them 25 % worse fails. Lower them (and add an order
// assertion) when the scheme improves; validation/mms.py gives the figures.
TEST(ManufacturedSolution, LatticeBoxErrorsStayBelowTheBaseline) {
  constexpr double margin = 1.25;
  struct Baseline {
    int n;
    double l2[3], max[3];
  };
  const Baseline baselines[] = {
      //    l2 u, v, p                    max u, v, p
      {10, {0.1638, 0.1638, 0.6378}, {0.1646, 0.1646, 0.5377}},
      {20, {0.05335, 0.05335, 0.1806}, {0.05523, 0.05523, 0.1711}},
  };
  const char* names[] = {"u", "v", "p"};
  for (const Baseline& b : baselines) {
    SCOPED_TRACE("N = " + std::to_string(b.n));
    const MmsErrors e = run_mms(b.n);
    EXPECT_LT(e.residual, 1e-7);
    for (int f = 0; f < 3; ++f) {
      SCOPED_TRACE(names[f]);
      EXPECT_LT(e.l2[f], margin * b.l2[f]);
      EXPECT_LT(e.max[f], margin * b.max[f]);
    }
  }
}

// The consistent boundary and operator set (quadratic velocity dummies,
// Neumann wall pressure, normalised Laplacian, corrected gradient; README,
// "Second-order pressure") converges at second order in u, v and p, in l2
// and max: measured orders from N = 20 to 40 of 1.98 (u, v l2), 2.00 (max),
// 2.17 (p l2) and 2.15 (p max), and 1.99-2.06 from 40 to 80
// (validation/results/mms.md). Bound 1.8, the target.
TEST(ManufacturedSolution, ConsistentSchemeIsSecondOrderOnTheLattice) {
  const std::vector<std::string> consistent = {"solver.dummy_velocity=quadratic", "solver.wall_pressure=neumann",
                                               "kernel.laplacian_correction=normalised",
                                               "kernel.gradient_correction=linear"};
  const MmsErrors coarse = run_mms(20, consistent), fine = run_mms(40, consistent);
  const char* names[] = {"u", "v", "p"};
  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE(names[f]);
    EXPECT_GT(std::log2(coarse.l2[f] / fine.l2[f]), 1.8);
    EXPECT_GT(std::log2(coarse.max[f] / fine.max[f]), 1.8);
  }
}

// The same set with the Laplacian exact for every quadratic
// (kernel.laplacian_correction = "quadratic", Fatehi & Manzari 2011) on the
// uniform gmsh meshes cases/mms/mesh_n20.toml and mesh_n40.toml (a triangle
// mesh's nodes: irregular supports). Measured orders from N = 20 to 40: l2
// u, v 1.77, 1.80, max u, v 1.69, 1.72, p 1.94 (l2) and 1.91 (max); from 40
// to 80 all of them 1.88-1.97 (validation/results/mms_lap_quadratic.md), so
// 20 is not yet asymptotic for the velocity's max. The normalised Laplacian,
// exact for |x - x_a|^2 alone, gave max u, v orders of 0.90, 0.99 from 20 to
// 40 (README, "Manufactured solutions"). Bounds: 1.6 for u and v, 1.8 for p.
TEST(ManufacturedSolution, QuadraticLaplacianIsSecondOrderOnAMesh) {
  const std::vector<std::string> consistent = {"solver.wall_pressure=neumann", "kernel.laplacian_correction=quadratic",
                                               "kernel.gradient_correction=linear"};
  const MmsErrors coarse = run_mms(20, consistent, "mesh"), fine = run_mms(40, consistent, "mesh");
  const char* names[] = {"u", "v", "p"};
  const double bound[] = {1.6, 1.6, 1.8};
  for (int f = 0; f < 3; ++f) {
    SCOPED_TRACE(names[f]);
    EXPECT_LT(fine.residual, 1e-7);
    EXPECT_GT(std::log2(coarse.l2[f] / fine.l2[f]), bound[f]);
    EXPECT_GT(std::log2(coarse.max[f] / fine.max[f]), bound[f]);
  }
}

}  // namespace
}  // namespace eisph
