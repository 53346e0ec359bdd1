#include "operators/mls_gradient.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "neighbours/point_grid.hpp"

namespace eisph {

MlsGradient build_mls_gradient(const ParticleSet& particles, const QuarticKernel& kernel,
                               const std::vector<SamplePoint>& points, const std::vector<bool>& excluded) {
  using Basis = Eigen::Matrix<double, 10, 1>;
  const double support = 1.5 * kernel.support_radius();
  const QuarticKernel weight(1.5 * kernel.h());  // the wider support
  const double h = weight.h();
  const auto basis = [h](double dx, double dy) {
    const double sx = dx / h, sy = dy / h;  // scaled for conditioning
    Basis p;
    p << 1.0, sx, sy, sx * sx, sx * sy, sy * sy, sx * sx * sx, sx * sx * sy, sx * sy * sy, sy * sy * sy;
    return p;
  };
  PointGrid grid(support, particles.period_x, particles.x_origin);
  for (std::size_t b = 0; b < particles.size(); ++b)
    if (excluded.empty() || !excluded[b]) grid.insert(b, particles.x[b], particles.y[b]);
  MlsGradient out;
  std::vector<Eigen::Triplet<double>> tx, ty;
  std::vector<int> near;
  std::vector<double> w;
  for (std::size_t s = 0; s < points.size(); ++s) {
    near.clear();
    w.clear();
    Eigen::Matrix<double, 10, 10> moment = Eigen::Matrix<double, 10, 10>::Zero();
    grid.for_each_near(points[s].x, points[s].y, [&](std::size_t b) {
      const double dx = -particles.separation_x(points[s].x, particles.x[b]), dy = particles.y[b] - points[s].y;
      const double r2 = dx * dx + dy * dy;
      if (r2 >= support * support) return;
      const double wb = particles.volume[b] * weight.value(std::sqrt(r2));
      const Basis pb = basis(dx, dy);
      moment.noalias() += wb * pb * pb.transpose();
      near.push_back(static_cast<int>(b));
      w.push_back(wb);
    });
    const Eigen::FullPivLU<Eigen::Matrix<double, 10, 10>> lu(moment);
    if (near.size() < 10 || lu.rank() < 10) {
      out.failed.push_back(static_cast<int>(s));
      continue;
    }
    const Basis cx = lu.solve(Basis::Unit(1)) / h, cy = lu.solve(Basis::Unit(2)) / h;  // d/dx of s_x = 1/h
    for (std::size_t k = 0; k < near.size(); ++k) {
      const auto b = static_cast<std::size_t>(near[k]);
      const Basis pb = basis(-particles.separation_x(points[s].x, particles.x[b]), particles.y[b] - points[s].y);
      tx.emplace_back(static_cast<int>(s), near[k], cx.dot(pb) * w[k]);
      ty.emplace_back(static_cast<int>(s), near[k], cy.dot(pb) * w[k]);
    }
  }
  const auto rows = static_cast<Eigen::Index>(points.size()), cols = static_cast<Eigen::Index>(particles.size());
  out.x.resize(rows, cols);
  out.y.resize(rows, cols);
  out.x.setFromTriplets(tx.begin(), tx.end());
  out.y.setFromTriplets(ty.begin(), ty.end());
  return out;
}

}  // namespace eisph
