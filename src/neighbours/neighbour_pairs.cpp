#include "neighbours/neighbour_pairs.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace eisph {

NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, const QuarticKernel& kernel) {
  if (particles.size() > 0 && !(particles.dx > 0))
    throw std::invalid_argument("neighbour search: the particle spacing dx must be > 0");
  if (particles.size() == 0) return find_neighbour_pairs(particles, 1.0);
  return find_neighbour_pairs(particles, kernel.h() / particles.dx);
}

NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, double h_over_dx) {
  const std::size_t n = particles.size();
  NeighbourPairs pairs;
  pairs.offset.assign(n + 1, 0);
  if (n == 0) return pairs;
  if (!(h_over_dx > 0)) throw std::invalid_argument("neighbour search: h/dx must be > 0");
  if (!particles.uniform() && particles.spacing.size() != n)
    throw std::invalid_argument("neighbour search: ParticleSet::spacing has " + std::to_string(particles.spacing.size()) +
                                " entries for " + std::to_string(n) + " particles");
  const bool uniform = particles.uniform();
  const double largest_spacing =
      uniform ? particles.dx : *std::max_element(particles.spacing.begin(), particles.spacing.end());
  const double radius = QuarticKernel::support_factor * h_over_dx * largest_spacing;
  // Cells a little wider than the support, so that a pair at r = 2.5 h to
  // within round-off never lands two cells apart.
  const double cell = radius * (1 + 1e-9);
  const auto [xmin, xmax] = std::minmax_element(particles.x.begin(), particles.x.end());
  const auto [ymin, ymax] = std::minmax_element(particles.y.begin(), particles.y.end());
  const bool periodic = particles.period_x > 0;
  const double x0 = periodic ? particles.x_origin : *xmin, y0 = *ymin;
  const auto cells_along = [&](double extent) {
    return static_cast<long>(std::floor(extent / cell)) + 1;
  };
  // Periodic x: a whole number of cells, each at least the support wide, over
  // the period; the cell columns wrap round.
  const long ncx = periodic ? static_cast<long>(std::floor(particles.period_x / cell)) : cells_along(*xmax - x0);
  const long ncy = cells_along(*ymax - y0);
  if (periodic && ncx < 3)
    throw std::invalid_argument("neighbour search: the periodic length " + std::to_string(particles.period_x) +
                                " m is shorter than three kernel supports (" + std::to_string(3 * radius) + " m)");
  const double cell_x = periodic ? particles.period_x / static_cast<double>(ncx) : cell;
  const auto cell_of = [&](double px, double py) {
    long cx = static_cast<long>(std::floor((px - x0) / cell_x));
    cx = periodic ? ((cx % ncx) + ncx) % ncx : std::clamp(cx, 0L, ncx - 1);
    const long cy = std::clamp(static_cast<long>((py - y0) / cell), 0L, ncy - 1);
    return std::pair{cx, cy};
  };

  // Bucket the particles by cell (counting sort).
  std::vector<std::size_t> cell_start(static_cast<std::size_t>(ncx * ncy) + 1, 0);
  std::vector<long> cell_index(n);
  for (std::size_t a = 0; a < n; ++a) {
    const auto [cx, cy] = cell_of(particles.x[a], particles.y[a]);
    cell_index[a] = cy * ncx + cx;
    ++cell_start[static_cast<std::size_t>(cell_index[a]) + 1];
  }
  for (std::size_t c = 1; c < cell_start.size(); ++c) cell_start[c] += cell_start[c - 1];
  std::vector<int> in_cell(n);
  {
    std::vector<std::size_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t a = 0; a < n; ++a)
      in_cell[fill[static_cast<std::size_t>(cell_index[a])]++] = static_cast<int>(a);
  }

  // Room for the pairs, as many per particle as a lattice of the largest
  // spacing has inside the support, pi (2.5 h/dx)^2, and a tenth more (the
  // rebuild every Lagrangian step spent a fifth of its time growing these).
  const double per_particle = 1.1 * 3.14159 * std::pow(QuarticKernel::support_factor * h_over_dx, 2);
  const auto expected = static_cast<std::size_t>(per_particle * static_cast<double>(n));
  for (auto* column : {&pairs.r, &pairs.rx, &pairs.ry, &pairs.w, &pairs.gx, &pairs.gy, &pairs.h}) column->reserve(expected);
  pairs.neighbour.reserve(expected);
  const QuarticKernel uniform_kernel(h_over_dx * particles.dx);
  for (std::size_t a = 0; a < n; ++a) {
    const double xa = particles.x[a], ya = particles.y[a];
    const double ha = smoothing_length(particles, a, h_over_dx);
    const auto [cx, cy] = cell_of(xa, ya);
    for (long jy = std::max(0L, cy - 1); jy <= std::min(ncy - 1, cy + 1); ++jy) {
      for (long kx = cx - 1; kx <= cx + 1; ++kx) {
        const long jx = periodic ? (kx + ncx) % ncx : kx;
        if (jx < 0 || jx >= ncx) continue;
        const auto c = static_cast<std::size_t>(jy * ncx + jx);
        for (std::size_t k = cell_start[c]; k < cell_start[c + 1]; ++k) {
          const int b = in_cell[k];
          if (static_cast<std::size_t>(b) == a) continue;
          const double rx = particles.separation_x(xa, particles.x[b]), ry = ya - particles.y[b];
          const double r2 = rx * rx + ry * ry;
          const double hab = uniform ? uniform_kernel.h() : 0.5 * (ha + smoothing_length(particles, b, h_over_dx));
          const double support = QuarticKernel::support_factor * hab;
          if (r2 >= support * support) continue;
          const QuarticKernel kernel = uniform ? uniform_kernel : QuarticKernel(hab);
          const double r = std::sqrt(r2);
          // Coincident particles (r = 0; moving particles can meet): dW/dr(0) = 0, so
          // grad W = 0, not 0/0.
          const double dwdr_over_r = r > 0 ? kernel.derivative(r) / r : 0.0;
          pairs.neighbour.push_back(b);
          pairs.r.push_back(r);
          pairs.rx.push_back(rx);
          pairs.ry.push_back(ry);
          pairs.w.push_back(kernel.value(r));
          pairs.gx.push_back(dwdr_over_r * rx);
          pairs.gy.push_back(dwdr_over_r * ry);
          pairs.h.push_back(hab);
        }
      }
    }
    pairs.offset[a + 1] = pairs.neighbour.size();
  }
  return pairs;
}

}  // namespace eisph
