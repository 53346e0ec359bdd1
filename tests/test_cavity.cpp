// End to end: the shear-driven cavity at Re = 100 on a coarse 30 x 30
// distribution, run to steady state, against Ghia, Ghia & Shin (1982).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "operators/mls_interpolation.hpp"
#include "solver/eisph_solver.hpp"

namespace {

using namespace eisph;

struct Table {
  std::vector<double> station, value;
};

// One Re column of a Ghia table (column 1 is Re = 100).
Table read_ghia(const std::string& file, int column) {
  const std::string path = std::string(EISPH_SOURCE_DIR) + "/../shared/reference/ghia1982/" + file;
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

// Relative l2 norm of cases.md over the table's stations.
double l2_error(const EisphSolver& solver, const Table& ref, bool vertical) {
  std::vector<SamplePoint> points;
  for (const double s : ref.station) points.push_back(vertical ? SamplePoint{0.5, s} : SamplePoint{s, 0.5});
  const Eigen::VectorXd sampled = build_mls_interpolation(solver.particles(), solver.kernel(), points) *
                                  (vertical ? solver.state().u : solver.state().v);
  double diff = 0, norm = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    diff += std::pow(sampled[static_cast<Eigen::Index>(k)] - ref.value[k], 2);
    norm += ref.value[k] * ref.value[k];
  }
  return std::sqrt(diff / norm);
}

struct CavityResult {
  bool steady;
  long steps;
  double l2_u, l2_v;
};

CavityResult run_cavity(DummyVelocityRule rule) {
  CaseConfig c;
  c.cavity.n = 30;
  c.fluid.nu = 0.01;  // Re = 100
  c.solver.dummy_velocity = rule;
  c.solver.projection = ProjectionScheme::nonincremental;
  EisphSolver solver(c);
  StepResult r;
  while (solver.state().time < 60.0) {
    r = solver.step();
    if (!std::isfinite(r.max_speed)) break;
    if (r.steady_residual < c.time.steady_tolerance) break;
  }
  return {r.steady_residual < c.time.steady_tolerance, solver.state().step,
          l2_error(solver, read_ghia("u_vertical_centerline.csv", 1), true),
          l2_error(solver, read_ghia("v_horizontal_centerline.csv", 1), false)};
}

TEST(CavityRe100, ReachesSteadyStateCloseToGhia) {
  const CavityResult mirror = run_cavity(DummyVelocityRule::mirror);
  ASSERT_TRUE(mirror.steady) << "not steady after " << mirror.steps << " steps";
  // Measured 0.023 (u) and 0.127 (v) at 30 x 30 with the mirror rule; the
  // 60 x 60 run gives 0.010 and 0.061, so these are O(dx) errors. Bounds: the
  // measured values plus 25 %, tight enough to catch a broken operator or
  // boundary rule (those move the errors by factors, not percent).
  EXPECT_LT(mirror.l2_u, 0.029);
  EXPECT_LT(mirror.l2_v, 0.16);
  // The paper's copy rule is first order at walls: measured about twice the
  // error of the mirror rule (0.052 and 0.275). Assert the ordering.
  const CavityResult copy = run_cavity(DummyVelocityRule::copy);
  ASSERT_TRUE(copy.steady);
  EXPECT_GT(copy.l2_u, 1.5 * mirror.l2_u);
  EXPECT_GT(copy.l2_v, 1.5 * mirror.l2_v);
}

}  // namespace
