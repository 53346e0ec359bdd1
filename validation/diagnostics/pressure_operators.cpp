// eisph_pressure_operators CASE OUT [section.key=value ...]
//
// A diagnostic (validation/diagnostics/pressure_spectrum.py; validation/README.md, "Why
// the meshes need pressure_stabilisation = 0.5"): writes the two operators of
// the stabilised projection on the pressure unknowns of a case,
//   OUT_A.mtx    A = S L P, the pressure matrix (linalg/poisson_solver.hpp)
//   OUT_DG.mtx   D~G = S D B G P, the divergence of the velocity correction
//                -G q as the projection applies it (B: the walls' homogeneous
//                velocity rule, boundary/boundary_conditions.hpp, apply_homogeneous)
// as Matrix Market files, and OUT_points.csv (x, y, spacing, volume, kind of
// each unknown) and OUT_mean.csv (the closed domain's mean weights; empty
// with an outlet). Built with -DEISPH_BUILD_DIAGNOSTICS=ON.
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <unsupported/Eigen/SparseExtra>

#include "app/case_particles.hpp"
#include "boundary/boundary_conditions.hpp"
#include "case/case_reader.hpp"
#include "linalg/poisson_solver.hpp"
#include "operators/operator_set.hpp"

int main(int argc, char** argv) {
  using namespace eisph;
  if (argc < 3) {
    std::cerr << "usage: eisph_pressure_operators CASE OUT [section.key=value ...]\n";
    return 2;
  }
  try {
    const CaseConfig c = read_case(argv[1], std::vector<std::string>(argv + 3, argv + argc));
    const std::string out = argv[2];
    ParticleSet p = make_case_particles(c);
    const SphOperators ops = build_sph_operators(p, c.kernel, c.solver.pressure_gradient);
    const BoundaryConditions bc(p, c.solver.dummy_velocity, c.solver.outlet_pressure, c.kernel.h_over_dx * p.dx,
                                c.solver.wall_pressure);
    const PressureSystem system = fold_pressure_system(ops.laplacian, bc, p);
    // B = E R: the momentum particles' values, walls 0, dummies by their rule.
    const auto& momentum = bc.momentum_particles();
    std::vector<Eigen::Triplet<double>> select;
    for (std::size_t i = 0; i < momentum.size(); ++i) select.emplace_back(static_cast<int>(i), momentum[i], 1.0);
    SparseMatrix R(static_cast<Eigen::Index>(momentum.size()), static_cast<Eigen::Index>(p.size()));
    R.setFromTriplets(select.begin(), select.end());
    const SparseMatrix B = bc.velocity_prolongation() * R;
    const SparseMatrix& P = bc.pressure_prolongation();
    const SparseMatrix DG = bc.unknown_rows() * (ops.divergence.x * B * ops.gradient().x * P +
                                                 ops.divergence.y * B * ops.gradient().y * P);
    Eigen::saveMarket(system.A, out + "_A.mtx");
    Eigen::saveMarket(DG, out + "_DG.mtx");
    std::ofstream points(out + "_points.csv");
    points << "x,y,spacing,volume,kind\n";
    for (const int k : bc.unknown_particles()) {
      const auto a = static_cast<std::size_t>(k);
      points << p.x[a] << "," << p.y[a] << "," << (p.spacing.empty() ? p.dx : p.spacing[a]) << "," << p.volume[a]
             << "," << static_cast<int>(p.kind[a]) << "\n";
    }
    std::ofstream mean(out + "_mean.csv");
    for (Eigen::Index i = 0; i < system.mean_weights.size(); ++i) mean << system.mean_weights[i] << "\n";
    std::cout << bc.unknown_particles().size() << " unknowns, smallest spacing " << p.dx << ", gradient rows left uncorrected "
              << ops.uncorrected_rows << "\n";
  } catch (const std::exception& e) {
    std::cerr << "eisph_pressure_operators: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
