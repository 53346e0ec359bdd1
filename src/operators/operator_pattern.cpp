#include "operators/operator_pattern.hpp"

#include <algorithm>
#include <stdexcept>

namespace eisph {

OperatorPattern::OperatorPattern(const ParticleSet& particles, const NeighbourPairs& pairs) {
  const std::size_t n = particles.size();
  if (pairs.rows() != n) throw std::invalid_argument("OperatorPattern: the pairs are not those of the particles");
  outer_.assign(n + 1, 0);
  pair_slot_.assign(pairs.size(), -1);
  diagonal_slot_.assign(n, -1);
  // Entries per column (the pairs pointing at it, and its own diagonal).
  std::vector<int> column_start(n + 1, 0);
  for (std::size_t a = 0; a < n; ++a) {
    if (!has_row(particles, pairs, a)) continue;
    outer_[a + 1] = static_cast<int>(pairs.offset[a + 1] - pairs.offset[a]) + 1;
    ++column_start[a + 1];
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k)
      ++column_start[static_cast<std::size_t>(pairs.neighbour[k]) + 1];
  }
  for (std::size_t a = 0; a < n; ++a) {
    outer_[a + 1] += outer_[a];
    column_start[a + 1] += column_start[a];
  }
  // The entries column by column (row a, source: pair k, or -1 - a for the diagonal) ...
  struct Entry {
    int row, source;
  };
  std::vector<Entry> by_column(static_cast<std::size_t>(column_start[n]));
  {
    std::vector<int> fill(column_start.begin(), column_start.end() - 1);
    for (std::size_t a = 0; a < n; ++a) {
      if (!has_row(particles, pairs, a)) continue;
      const int row = static_cast<int>(a);
      by_column[static_cast<std::size_t>(fill[a]++)] = {row, -1 - row};
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k)
        by_column[static_cast<std::size_t>(fill[static_cast<std::size_t>(pairs.neighbour[k])]++)] = {row, static_cast<int>(k)};
    }
  }
  // ... then dealt out to their rows in column order, so each row's columns come sorted.
  inner_.resize(static_cast<std::size_t>(outer_[n]));
  std::vector<int> fill(outer_.begin(), outer_.end() - 1);
  for (std::size_t c = 0; c < n; ++c)
    for (int e = column_start[c]; e < column_start[c + 1]; ++e) {
      const Entry entry = by_column[static_cast<std::size_t>(e)];
      const int position = fill[static_cast<std::size_t>(entry.row)]++;
      inner_[static_cast<std::size_t>(position)] = static_cast<int>(c);
      if (entry.source >= 0) pair_slot_[static_cast<std::size_t>(entry.source)] = position;
      else diagonal_slot_[static_cast<std::size_t>(-1 - entry.source)] = position;
    }
}

SparseMatrix OperatorPattern::matrix(const std::vector<double>& values) const {
  if (values.size() != inner_.size()) throw std::invalid_argument("OperatorPattern: one value per entry");
  const auto n = static_cast<Eigen::Index>(rows());
  return compressed_matrix(n, n, outer_, inner_, values);
}

}  // namespace eisph
