// One neighbour search producing, for every particle a, the list of particles
// b != a with r_ab < 2.5 h_ab, in CSR form, with r_ab, W_ab and grad_a W_ab,
// in two dimensions or, for a set with z coordinates
// (ParticleSet::dimension() = 3), in three: cubic cells, 27 searched, the
// kernel's 3-D normalisation, and the z components rz, gz.
// With a periodic x (ParticleSet::period_x > 0), x_ab is taken to the nearest
// image, so every operator built from the pairs is periodic too.
//
// Smoothing length. Each particle has h_a = (h/dx) s_a, s_a its local spacing
// (ParticleSet::spacing; the uniform dx when that is empty), and a pair uses
// the mean
//   h_ab = (h_a + h_b) / 2,   W_ab = W(r_ab, h_ab)
// which is symmetric (W_ab = W_ba, grad_a W_ab = -grad_b W_ba), so the
// divergence and gradient keep their pairwise antisymmetry and momentum is
// exchanged in equal and opposite amounts. The support of a pair is
// 2.5 h_ab: a particle in a refined region sees about the same number of
// neighbours as one in a coarse region, which is what makes refinement
// resolve (a fixed h would smooth the refined region at the coarse scale).
// On a uniform distribution h_ab = h and everything is as before.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "kernel/quartic_kernel.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

struct NeighbourPairs {
  // Pairs of particle a are the entries offset[a] .. offset[a+1]-1.
  std::vector<std::size_t> offset;
  // The rows searched, [first_row, end_row): a search by rows (one MPI rank's
  // block of the particles) leaves the others' rows empty.
  std::size_t first_row = 0, end_row = static_cast<std::size_t>(-1);
  std::vector<int> neighbour;   // b
  std::vector<double> r;        // |x_a - x_b|
  std::vector<double> rx, ry;   // x_a - x_b (the paper's x_ab)
  std::vector<double> rz;       // 3-D only (else empty): z_a - z_b
  std::vector<double> w;        // W_ab
  std::vector<double> gx, gy;   // grad_a W_ab = dW/dr x_ab / r
  std::vector<double> gz;       // 3-D only (else empty)
  std::vector<double> h;        // h_ab

  std::size_t rows() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t size() const { return neighbour.size(); }
  bool searched(std::size_t a) const { return a >= first_row && a < end_row; }
};

// The search itself, kept for several blocks of rows: the cell list of every
// particle (cells just wider than the largest support 2.5 h_ab, about 30
// bytes a particle) is made once, and each call searches the rows asked for.
class NeighbourSearch {
 public:
  NeighbourSearch(const ParticleSet& particles, double h_over_dx);
  ~NeighbourSearch();
  NeighbourSearch(const NeighbourSearch&) = delete;
  NeighbourSearch& operator=(const NeighbourSearch&) = delete;

  // The pairs of the rows [first_row, end_row); the other rows are empty.
  NeighbourPairs pairs(std::size_t first_row, std::size_t end_row);
  // The number of pairs of each of the rows [first_row, end_row) (0 elsewhere), none stored.
  std::vector<int> counts(std::size_t first_row, std::size_t end_row);

 private:
  class CellList;
  const ParticleSet& particles_;
  double h_over_dx_;
  std::unique_ptr<CellList> cells_;  // null for an empty set
};

// Cell-list search, O(N), cells just wider than the largest support 2.5 h_ab.
NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, double h_over_dx);
// The pairs of the rows [first_row, end_row) alone (every particle is a
// candidate neighbour); the other rows are empty.
NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, double h_over_dx, std::size_t first_row,
                                    std::size_t end_row);
// The number of pairs of every particle, without storing them (the same
// search): what a row of the operators costs, for splitting the particles
// over MPI ranks before the operators are built.
std::vector<int> count_neighbours(const ParticleSet& particles, double h_over_dx);
// The same with h/dx = kernel.h() / particles.dx (kernel: the smoothing
// length at the spacing dx).
NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, const QuarticKernel& kernel);

// h_a = (h/dx) s_a, the smoothing length of particle a alone (its W_aa).
inline double smoothing_length(const ParticleSet& particles, std::size_t a, double h_over_dx) {
  return h_over_dx * particles.spacing_of(a);
}

}  // namespace eisph
