// The sparsity shared by every pair operator (D, G, L): row a of an
// equation-carrying particle holds a column for each of its neighbours b and
// one for itself, in increasing column order; dummy rows are empty. The
// pattern is computed once per set of neighbour pairs (a counting sort of the
// pairs by column, O(pairs)) and each operator then only writes its values
// into it, pair k to slot(k), its row sum to diagonal(a): the same compressed
// row-major matrix that assembling the entries and sorting them would give.
#pragma once

#include <cstddef>
#include <vector>

#include "neighbours/neighbour_pairs.hpp"
#include "operators/sph_operators.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

class OperatorPattern {
 public:
  OperatorPattern(const ParticleSet& particles, const NeighbourPairs& pairs);

  std::size_t rows() const { return outer_.size() - 1; }
  std::size_t entries() const { return inner_.size(); }
  // The value slot of pair k (k in row a's pairs, a carrying equations) and of row a's diagonal.
  int slot(std::size_t k) const { return pair_slot_[k]; }
  int diagonal(std::size_t a) const { return diagonal_slot_[a]; }
  // The matrix of this pattern with the given values (one per entry, by slot).
  SparseMatrix matrix(const std::vector<double>& values) const;

 private:
  std::vector<int> outer_, inner_;
  std::vector<int> pair_slot_, diagonal_slot_;  // -1: a dummy's row (no entry)
};

}  // namespace eisph
