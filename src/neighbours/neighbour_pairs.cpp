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

  // The positions (and smoothing lengths) in cell order, so that a cell's
  // candidates are read in sequence.
  std::vector<double> sorted_x(n), sorted_y(n), sorted_h(uniform ? 0 : n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto b = static_cast<std::size_t>(in_cell[k]);
    sorted_x[k] = particles.x[b];
    sorted_y[k] = particles.y[b];
    if (!uniform) sorted_h[k] = smoothing_length(particles, b, h_over_dx);
  }

  // First the pairs within the support (b, x_ab, r_ab^2 in r, h_ab): each
  // particle's candidates are tested without a branch (each candidate's slot
  // is written to the next place of a scratch row, which advances only if it
  // is a pair) and its pairs then appended; then, in a loop of independent iterations, r_ab, W_ab and
  // grad_a W_ab. Room reserved for as many pairs per particle as a lattice of
  // the largest spacing has inside the support, pi (2.5 h/dx)^2, and a tenth more.
  const double per_particle = 1.1 * 3.14159 * std::pow(QuarticKernel::support_factor * h_over_dx, 2);
  const auto expected = static_cast<std::size_t>(per_particle * static_cast<double>(n));
  for (auto* column : {&pairs.r, &pairs.rx, &pairs.ry, &pairs.h}) column->reserve(expected);
  pairs.neighbour.reserve(expected);
  std::vector<std::size_t> row;  // the cell-order slots of a particle's pairs
  const QuarticKernel uniform_kernel(h_over_dx * particles.dx);
  const double uniform_h = uniform_kernel.h();
  for (std::size_t a = 0; a < n; ++a) {
    const double xa = particles.x[a], ya = particles.y[a];
    const double ha = smoothing_length(particles, a, h_over_dx);
    const auto [cx, cy] = cell_of(xa, ya);
    std::size_t cells[9], cell_count = 0, candidates = 0;
    for (long jy = std::max(0L, cy - 1); jy <= std::min(ncy - 1, cy + 1); ++jy)
      for (long kx = cx - 1; kx <= cx + 1; ++kx) {
        const long jx = periodic ? (kx + ncx) % ncx : kx;
        if (jx < 0 || jx >= ncx) continue;
        cells[cell_count] = static_cast<std::size_t>(jy * ncx + jx);
        candidates += cell_start[cells[cell_count] + 1] - cell_start[cells[cell_count]];
        ++cell_count;
      }
    if (candidates > row.size()) row.resize(candidates);
    const auto pair_of = [&](std::size_t k, double& rx, double& ry, double& r2, double& hab) {
      rx = particles.separation_x(xa, sorted_x[k]);
      ry = ya - sorted_y[k];
      r2 = rx * rx + ry * ry;
      hab = uniform ? uniform_h : 0.5 * (ha + sorted_h[k]);
    };
    std::size_t count = 0;
    for (std::size_t i = 0; i < cell_count; ++i)
      for (std::size_t k = cell_start[cells[i]]; k < cell_start[cells[i] + 1]; ++k) {
        double rx, ry, r2, hab;
        pair_of(k, rx, ry, r2, hab);
        const double support = QuarticKernel::support_factor * hab;
        row[count] = k;
        count += static_cast<std::size_t>(!(r2 >= support * support) & (static_cast<std::size_t>(in_cell[k]) != a));
      }
    for (std::size_t i = 0; i < count; ++i) {
      double rx, ry, r2, hab;
      pair_of(row[i], rx, ry, r2, hab);
      pairs.neighbour.push_back(in_cell[row[i]]);
      pairs.rx.push_back(rx);
      pairs.ry.push_back(ry);
      pairs.r.push_back(r2);
      pairs.h.push_back(hab);
    }
    pairs.offset[a + 1] = pairs.neighbour.size();
  }
  const std::size_t count = pairs.neighbour.size();
  pairs.w.resize(count);
  pairs.gx.resize(count);
  pairs.gy.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    const QuarticKernel kernel = uniform ? uniform_kernel : QuarticKernel(pairs.h[k]);
    const double r = std::sqrt(pairs.r[k]);
    // Coincident particles (r = 0; moving particles can meet): dW/dr(0) = 0, so
    // grad W = 0, not 0/0.
    const auto [w, dwdr] = kernel.value_and_derivative(r);
    const double dwdr_over_r = r > 0 ? dwdr / r : 0.0;
    pairs.r[k] = r;
    pairs.w[k] = w;
    pairs.gx[k] = dwdr_over_r * pairs.rx[k];
    pairs.gy[k] = dwdr_over_r * pairs.ry[k];
  }
  return pairs;
}

}  // namespace eisph
