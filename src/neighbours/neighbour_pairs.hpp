// One neighbour search producing, for every particle a, the list of particles
// b != a with r_ab < 2.5 h, in CSR form, with r_ab and grad_a W_ab. With a
// periodic x (ParticleSet::period_x > 0), x_ab is taken to the nearest image,
// so every operator built from the pairs is periodic too.
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/quartic_kernel.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

struct NeighbourPairs {
  // Pairs of particle a are the entries offset[a] .. offset[a+1]-1.
  std::vector<std::size_t> offset;
  std::vector<int> neighbour;   // b
  std::vector<double> r;        // |x_a - x_b|
  std::vector<double> rx, ry;   // x_a - x_b (the paper's x_ab)
  std::vector<double> w;        // W_ab
  std::vector<double> gx, gy;   // grad_a W_ab = dW/dr x_ab / r

  std::size_t rows() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t size() const { return neighbour.size(); }
};

// Cell-list search, O(N), cells just wider than 2.5 h.
NeighbourPairs find_neighbour_pairs(const ParticleSet& particles, const QuarticKernel& kernel);

}  // namespace eisph
