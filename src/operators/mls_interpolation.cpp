#include "operators/mls_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "neighbours/point_grid.hpp"

namespace eisph {

SparseMatrix build_mls_interpolation(const ParticleSet& particles, const QuarticKernel& kernel,
                                     const std::vector<SamplePoint>& points, const std::vector<bool>& excluded) {
  using Basis = Eigen::Matrix<double, 6, 1>;
  double h = kernel.h();
  const auto basis = [&h](double dx, double dy) {
    const double sx = dx / h, sy = dy / h;  // scaled for conditioning
    return Basis(1.0, sx, sy, sx * sx, sx * sy, sy * sy);
  };
  const auto offset_x = [&](std::size_t s, std::size_t b) { return -particles.separation_x(points[s].x, particles.x[b]); };
  // The particles taking part, in a grid of cells as wide as the widest support.
  const bool uniform = particles.uniform();
  double widest = kernel.support_radius();
  if (!uniform)
    for (const double sb : particles.spacing) widest = std::max(widest, kernel.support_radius() * sb / particles.dx);
  PointGrid grid(widest, particles.period_x, particles.x_origin);
  for (std::size_t b = 0; b < particles.size(); ++b)
    if (excluded.empty() || !excluded[b]) grid.insert(b, particles.x[b], particles.y[b]);
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<int> near;
  std::vector<double> weight;
  std::vector<Basis, Eigen::aligned_allocator<Basis>> near_basis;  // P(x_b - x_s), kept for the weights
  for (std::size_t s = 0; s < points.size(); ++s) {
    near.clear();
    weight.clear();
    near_basis.clear();
    QuarticKernel local = kernel;
    if (!uniform) {  // h of the nearest particle (one is always within the widest support)
      std::size_t nearest = particles.size();
      double closest = std::numeric_limits<double>::infinity();
      grid.for_each_near(points[s].x, points[s].y, [&](std::size_t b) {
        const double r2 = std::pow(offset_x(s, b), 2) + std::pow(particles.y[b] - points[s].y, 2);
        if (r2 < closest) closest = r2, nearest = b;
      });
      if (nearest == particles.size())
        throw std::runtime_error("MLS interpolation: no particle near the sample point (" + std::to_string(points[s].x) +
                                 ", " + std::to_string(points[s].y) + ")");
      local = QuarticKernel(kernel.h() * particles.spacing[nearest] / particles.dx);
    }
    h = local.h();
    const double radius = local.support_radius();
    Eigen::Matrix<double, 6, 6> moment = Eigen::Matrix<double, 6, 6>::Zero();
    grid.for_each_near(points[s].x, points[s].y, [&](std::size_t b) {
      const double dx = offset_x(s, b), dy = particles.y[b] - points[s].y;
      const double r2 = dx * dx + dy * dy;
      if (r2 >= radius * radius) return;
      const double wb = particles.volume[b] * local.value(std::sqrt(r2));
      const Basis pb = basis(dx, dy);
      moment.noalias() += wb * pb * pb.transpose();
      near.push_back(static_cast<int>(b));
      weight.push_back(wb);
      near_basis.push_back(pb);
    });
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(moment);
    if (near.size() < 6 || lu.rank() < 6)
      throw std::runtime_error("MLS interpolation: too few particles around the sample point (" +
                               std::to_string(points[s].x) + ", " + std::to_string(points[s].y) + ")");
    const Basis c = lu.solve(Basis::Unit(0));  // M^{-1} P(0), M symmetric
    for (std::size_t k = 0; k < near.size(); ++k) {
      const double psi = c.dot(near_basis[k]) * weight[k];
      triplets.emplace_back(static_cast<int>(s), near[k], psi);
    }
  }
  SparseMatrix m(static_cast<Eigen::Index>(points.size()), static_cast<Eigen::Index>(particles.size()));
  m.setFromTriplets(triplets.begin(), triplets.end());
  return m;
}

}  // namespace eisph
