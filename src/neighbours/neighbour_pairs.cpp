#include "neighbours/neighbour_pairs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace eisph {

NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, const QuarticKernel& kernel) {
  if (particles.size() > 0 && !(particles.dx > 0))
    throw std::invalid_argument("neighbour search: the particle spacing dx must be > 0");
  if (particles.size() == 0) return find_neighbour_pairs(particles, 1.0);
  if (kernel.dimension() != particles.dimension())
    throw std::invalid_argument("neighbour search: a " + std::to_string(kernel.dimension()) + "-D kernel for a " +
                                std::to_string(particles.dimension()) + "-D particle set");
  return find_neighbour_pairs(particles, kernel.h() / particles.dx);
}

// The cell list of the particles: cells a little wider than the largest
// support, the particles bucketed by cell (a counting sort), their positions
// and smoothing lengths in cell order, so that a cell's candidates are read
// in sequence. candidates(a, f) calls f(rx, ry, rz, r2, h_ab, b) for every
// neighbour b != a of particle a with r_ab < 2.5 h_ab. A 2-D set is a 3-D one
// with a single layer of cells and rz = 0 (its pairs are those of the plane
// search, bit for bit).
class NeighbourSearch::CellList {
 public:
  CellList(const ParticleSet& particles, double h_over_dx)
      : particles_(particles), h_over_dx_(h_over_dx), uniform_(particles.uniform()),
        uniform_h_(QuarticKernel(h_over_dx * particles.dx).h()) {
    const std::size_t n = particles.size();
    if (!(h_over_dx > 0)) throw std::invalid_argument("neighbour search: h/dx must be > 0");
    if (!particles.uniform() && particles.spacing.size() != n)
      throw std::invalid_argument("neighbour search: ParticleSet::spacing has " +
                                  std::to_string(particles.spacing.size()) + " entries for " + std::to_string(n) +
                                  " particles");
    const double largest_spacing =
        uniform_ ? particles.dx : *std::max_element(particles.spacing.begin(), particles.spacing.end());
    const double radius = QuarticKernel::support_factor * h_over_dx * largest_spacing;
    // Cells a little wider than the support, so that a pair at r = 2.5 h to
    // within round-off never lands two cells apart.
    cell_ = radius * (1 + 1e-9);
    const auto [xmin, xmax] = std::minmax_element(particles.x.begin(), particles.x.end());
    const auto [ymin, ymax] = std::minmax_element(particles.y.begin(), particles.y.end());
    three_d_ = particles.dimension() == 3;
    if (three_d_ && particles.z.size() != n)
      throw std::invalid_argument("neighbour search: ParticleSet::z has " + std::to_string(particles.z.size()) +
                                  " entries for " + std::to_string(n) + " particles");
    periodic_ = particles.period_x > 0;
    x0_ = periodic_ ? particles.x_origin : *xmin;
    y0_ = *ymin;
    const auto cells_along = [&](double extent) { return static_cast<long>(std::floor(extent / cell_)) + 1; };
    // Periodic x: a whole number of cells, each at least the support wide, over
    // the period; the cell columns wrap round.
    ncx_ = periodic_ ? static_cast<long>(std::floor(particles.period_x / cell_)) : cells_along(*xmax - x0_);
    ncy_ = cells_along(*ymax - y0_);
    if (three_d_) {
      const auto [zmin, zmax] = std::minmax_element(particles.z.begin(), particles.z.end());
      z0_ = *zmin;
      ncz_ = cells_along(*zmax - z0_);
    }
    if (periodic_ && ncx_ < 3)
      throw std::invalid_argument("neighbour search: the periodic length " + std::to_string(particles.period_x) +
                                  " m is shorter than three kernel supports (" + std::to_string(3 * radius) + " m)");
    cell_x_ = periodic_ ? particles.period_x / static_cast<double>(ncx_) : cell_;

    cell_start_.assign(static_cast<std::size_t>(ncx_ * ncy_ * ncz_) + 1, 0);
    std::vector<long> cell_index(n);
    for (std::size_t a = 0; a < n; ++a) {
      const auto [cx, cy, cz] = cell_of(a);
      cell_index[a] = (cz * ncy_ + cy) * ncx_ + cx;
      ++cell_start_[static_cast<std::size_t>(cell_index[a]) + 1];
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
    in_cell_.resize(n);
    {
      std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
      for (std::size_t a = 0; a < n; ++a)
        in_cell_[fill[static_cast<std::size_t>(cell_index[a])]++] = static_cast<int>(a);
    }
    sorted_x_.resize(n);
    sorted_y_.resize(n);
    sorted_z_.resize(three_d_ ? n : 0);
    sorted_h_.resize(uniform_ ? 0 : n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto b = static_cast<std::size_t>(in_cell_[k]);
      sorted_x_[k] = particles.x[b];
      sorted_y_[k] = particles.y[b];
      if (three_d_) sorted_z_[k] = particles.z[b];
      if (!uniform_) sorted_h_[k] = smoothing_length(particles, b, h_over_dx);
    }
  }

  bool three_d() const { return three_d_; }

  double uniform_h() const { return uniform_h_; }

  // Each candidate is tested without a branch (its slot is written to the
  // next place of a scratch row, which advances only if it is a pair); the
  // pairs are then visited in cell order. The search is compiled apart for
  // 2-D sets, so that their candidates take no z arithmetic.
  template <class Visit>
  void candidates(std::size_t a, Visit&& visit) {
    if (three_d_) candidates_in<true>(a, visit);
    else candidates_in<false>(a, visit);
  }

 private:
  template <bool ThreeD, class Visit>
  void candidates_in(std::size_t a, Visit& visit) {
    const double xa = particles_.x[a], ya = particles_.y[a];
    double za = 0.0;
    if constexpr (ThreeD) za = particles_.z[a];
    const double ha = smoothing_length(particles_, a, h_over_dx_);
    const auto [cx, cy, cz] = cell_of(a);
    std::size_t cells[27], cell_count = 0, candidates = 0;
    for (long jz = std::max(0L, cz - 1); jz <= std::min(ncz_ - 1, cz + 1); ++jz)
      for (long jy = std::max(0L, cy - 1); jy <= std::min(ncy_ - 1, cy + 1); ++jy)
        for (long kx = cx - 1; kx <= cx + 1; ++kx) {
          const long jx = periodic_ ? (kx + ncx_) % ncx_ : kx;
          if (jx < 0 || jx >= ncx_) continue;
          cells[cell_count] = static_cast<std::size_t>((jz * ncy_ + jy) * ncx_ + jx);
          candidates += cell_start_[cells[cell_count] + 1] - cell_start_[cells[cell_count]];
          ++cell_count;
        }
    if (candidates > row_.size()) row_.resize(candidates);
    const auto pair_of = [&](std::size_t k, double& rx, double& ry, double& rz, double& r2, double& hab) {
      rx = particles_.separation_x(xa, sorted_x_[k]);
      ry = ya - sorted_y_[k];
      r2 = rx * rx + ry * ry;
      rz = 0.0;
      if constexpr (ThreeD) {
        rz = za - sorted_z_[k];
        r2 += rz * rz;
      }
      hab = uniform_ ? uniform_h_ : 0.5 * (ha + sorted_h_[k]);
    };
    std::size_t count = 0;
    for (std::size_t i = 0; i < cell_count; ++i)
      for (std::size_t k = cell_start_[cells[i]]; k < cell_start_[cells[i] + 1]; ++k) {
        double rx, ry, rz, r2, hab;
        pair_of(k, rx, ry, rz, r2, hab);
        const double support = QuarticKernel::support_factor * hab;
        row_[count] = k;
        count += static_cast<std::size_t>(!(r2 >= support * support) & (static_cast<std::size_t>(in_cell_[k]) != a));
      }
    for (std::size_t i = 0; i < count; ++i) {
      double rx, ry, rz, r2, hab;
      pair_of(row_[i], rx, ry, rz, r2, hab);
      visit(rx, ry, rz, r2, hab, in_cell_[row_[i]]);
    }
  }

  std::array<long, 3> cell_of(std::size_t a) const {
    long cx = static_cast<long>(std::floor((particles_.x[a] - x0_) / cell_x_));
    cx = periodic_ ? ((cx % ncx_) + ncx_) % ncx_ : std::clamp(cx, 0L, ncx_ - 1);
    const long cy = std::clamp(static_cast<long>((particles_.y[a] - y0_) / cell_), 0L, ncy_ - 1);
    const long cz = three_d_ ? std::clamp(static_cast<long>((particles_.z[a] - z0_) / cell_), 0L, ncz_ - 1) : 0L;
    return {cx, cy, cz};
  }

  const ParticleSet& particles_;
  double h_over_dx_;
  bool uniform_, periodic_ = false, three_d_ = false;
  double uniform_h_, cell_ = 0, cell_x_ = 0, x0_ = 0, y0_ = 0, z0_ = 0;
  long ncx_ = 0, ncy_ = 0, ncz_ = 1;  // 2-D: one layer of cells
  std::vector<std::size_t> cell_start_;
  std::vector<int> in_cell_;
  std::vector<double> sorted_x_, sorted_y_, sorted_z_, sorted_h_;
  std::vector<std::size_t> row_;  // the cell-order slots of a particle's pairs
};

NeighbourSearch::NeighbourSearch(const ParticleSet& particles, double h_over_dx)
    : particles_(particles), h_over_dx_(h_over_dx),
      cells_(particles.size() > 0 ? std::make_unique<CellList>(particles, h_over_dx) : nullptr) {}

NeighbourSearch::~NeighbourSearch() = default;

NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, double h_over_dx) {
  return find_neighbour_pairs(particles, h_over_dx, 0, particles.size());
}

std::vector<int> count_neighbours(const ParticleSet& particles, double h_over_dx) {
  return NeighbourSearch(particles, h_over_dx).counts(0, particles.size());
}

NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, double h_over_dx, std::size_t first_row,
                                    std::size_t end_row) {
  return NeighbourSearch(particles, h_over_dx).pairs(first_row, end_row);
}

std::vector<int> NeighbourSearch::counts(std::size_t first_row, std::size_t end_row) {
  if (first_row > end_row || end_row > particles_.size()) throw std::invalid_argument("neighbour search: rows out of range");
  std::vector<int> counts(particles_.size(), 0);
  for (std::size_t a = first_row; a < end_row; ++a)
    cells_->candidates(a, [&](double, double, double, double, double, int) { ++counts[a]; });
  return counts;
}

NeighbourPairs NeighbourSearch::pairs(std::size_t first_row, std::size_t end_row) {
  const std::size_t n = particles_.size();
  if (first_row > end_row || end_row > n) throw std::invalid_argument("neighbour search: rows out of range");
  NeighbourPairs pairs;
  pairs.offset.assign(n + 1, 0);
  pairs.first_row = first_row;
  pairs.end_row = end_row;
  if (n == 0) return pairs;
  CellList& cells = *cells_;
  const bool uniform = particles_.uniform();
  const double h_over_dx = h_over_dx_;
  // First the pairs within the support (b, x_ab, r_ab^2 in r, h_ab), row by
  // row; then, in a loop of independent iterations, r_ab, W_ab and
  // grad_a W_ab. Room reserved for as many pairs per particle as a lattice of
  // the largest spacing has inside the support, pi (2.5 h/dx)^2, and a tenth more.
  // (3-D: 4/3 pi (2.5 h/dx)^3.)
  const bool three_d = cells.three_d();
  const double reach = QuarticKernel::support_factor * h_over_dx;
  const double per_particle = 1.1 * 3.14159 * (three_d ? 4.0 / 3.0 * reach * reach * reach : reach * reach);
  const auto expected = static_cast<std::size_t>(per_particle * static_cast<double>(end_row - first_row));
  for (auto* column : {&pairs.r, &pairs.rx, &pairs.ry, &pairs.h}) column->reserve(expected);
  if (three_d) pairs.rz.reserve(expected);
  pairs.neighbour.reserve(expected);
  for (std::size_t a = first_row; a < end_row; ++a) {
    cells.candidates(a, [&](double rx, double ry, double rz, double r2, double hab, int b) {
      pairs.neighbour.push_back(b);
      pairs.rx.push_back(rx);
      pairs.ry.push_back(ry);
      if (three_d) pairs.rz.push_back(rz);
      pairs.r.push_back(r2);
      pairs.h.push_back(hab);
    });
    pairs.offset[a + 1] = pairs.neighbour.size();
  }
  for (std::size_t a = end_row; a < n; ++a) pairs.offset[a + 1] = pairs.neighbour.size();
  const std::size_t count = pairs.neighbour.size();
  pairs.w.resize(count);
  pairs.gx.resize(count);
  pairs.gy.resize(count);
  pairs.gz.resize(three_d ? count : 0);
  const int dimension = particles_.dimension();
  const QuarticKernel uniform_kernel(cells.uniform_h(), dimension);
  for (std::size_t k = 0; k < count; ++k) {
    const QuarticKernel kernel = uniform ? uniform_kernel : QuarticKernel(pairs.h[k], dimension);
    const double r = std::sqrt(pairs.r[k]);
    // Coincident particles (r = 0; moving particles can meet): dW/dr(0) = 0, so
    // grad W = 0, not 0/0.
    const auto [w, dwdr] = kernel.value_and_derivative(r);
    const double dwdr_over_r = r > 0 ? dwdr / r : 0.0;
    pairs.r[k] = r;
    pairs.w[k] = w;
    pairs.gx[k] = dwdr_over_r * pairs.rx[k];
    pairs.gy[k] = dwdr_over_r * pairs.ry[k];
    if (three_d) pairs.gz[k] = dwdr_over_r * pairs.rz[k];
  }
  return pairs;
}

}  // namespace eisph
