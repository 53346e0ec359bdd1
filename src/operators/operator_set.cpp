#include "operators/operator_set.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "operators/operator_pattern.hpp"

namespace eisph {

void assign_initial_volumes(ParticleSet& particles, const OperatorOptions& kernel) {
  if (particles.uniform()) return;
  assign_kernel_sum_volumes(particles, find_neighbour_pairs(particles, kernel.h_over_dx), kernel.h_over_dx);
}

namespace {

// Steps 3-5 on the rows the pairs were searched for, in the order their
// inputs need: L from the kernel's own gradients, then the gradient
// correction (in the pairs, when asked), then D and the symmetric G.
struct RowOperators {
  SparseMatrix laplacian;
  VectorOperator divergence, symmetric_gradient;  // symmetric_gradient: empty unless asked for
  std::size_t uncorrected_rows = 0;                // this set of rows' alone
};

RowOperators build_rows(const ParticleSet& particles, NeighbourPairs& pairs, const OperatorOptions& kernel,
                        PressureGradient gradient_form) {
  RowOperators rows;
  const OperatorPattern pattern(particles, pairs);
  rows.laplacian = build_laplacian(particles, pairs, pattern, kernel.eta_over_h, kernel.laplacian_correction);
  if (kernel.gradient_correction == GradientCorrection::linear)
    rows.uncorrected_rows = correct_kernel_gradients(particles, pairs);
  rows.divergence = build_divergence(particles, pairs, pattern);
  // The difference gradient's matrices are the divergence's (sph_operators.hpp).
  if (gradient_form == PressureGradient::symmetric)
    rows.symmetric_gradient = build_symmetric_gradient(particles, pairs, pattern);
  return rows;
}

// The values of a matrix of L's pattern (every pair operator built on one OperatorPattern).
std::vector<double> values_in_pattern(const SparseMatrix& m, const SparseMatrix& laplacian) {
  if (!same_pattern(m, laplacian)) throw std::logic_error("build_sph_operators: an operator not in L's pattern");
  return {m.valuePtr(), m.valuePtr() + m.nonZeros()};
}

}  // namespace

SphOperators build_sph_operators(ParticleSet& particles, const OperatorOptions& kernel,
                                 PressureGradient gradient_form, VolumeRule volumes, const RowSplit& rows) {
  if (rows.rows() != 0 && rows.rows() != static_cast<Eigen::Index>(particles.size()))
    throw std::invalid_argument("build_sph_operators: the row split is not one of the particles");
  const bool by_rows = rows.distributed();
  SphOperators ops;
  ops.pairs = by_rows ? find_neighbour_pairs(particles, kernel.h_over_dx, static_cast<std::size_t>(rows.first()),
                                             static_cast<std::size_t>(rows.end()))
                      : find_neighbour_pairs(particles, kernel.h_over_dx);
  ops.pair_count = static_cast<std::size_t>(rows.sum(static_cast<double>(ops.pairs.size())));
  if (volumes == VolumeRule::kernel_sum_if_non_uniform && !particles.uniform()) {
    assign_kernel_sum_volumes(particles, ops.pairs, kernel.h_over_dx);
    if (by_rows) rows.gather(particles.volume);  // the neighbours' V_b, from the ranks that own them
  }
  RowOperators built = build_rows(particles, ops.pairs, kernel, gradient_form);
  ops.uncorrected_rows = static_cast<std::size_t>(rows.sum(static_cast<double>(built.uncorrected_rows)));
  ops.laplacian = std::move(built.laplacian);
  ops.divergence_x = values_in_pattern(built.divergence.x, ops.laplacian);
  ops.divergence_y = values_in_pattern(built.divergence.y, ops.laplacian);
  const bool three_d = particles.dimension() == 3;
  if (three_d) ops.divergence_z = values_in_pattern(built.divergence.z, ops.laplacian);
  if (gradient_form == PressureGradient::symmetric) {
    ops.symmetric_gradient_x = values_in_pattern(built.symmetric_gradient.x, ops.laplacian);
    ops.symmetric_gradient_y = values_in_pattern(built.symmetric_gradient.y, ops.laplacian);
    if (three_d) ops.symmetric_gradient_z = values_in_pattern(built.symmetric_gradient.z, ops.laplacian);
  }
  return ops;
}

namespace {

// Matrices of N rows whose row a will hold `entries[a]` entries, every value
// still to be written (build_sph_operators_in_blocks).
SparseMatrix allocated_matrix(const std::vector<int>& entries) {
  const auto n = static_cast<Eigen::Index>(entries.size());
  SparseMatrix m(n, n);
  long total = 0;
  for (const int e : entries) total += e;
  m.resizeNonZeros(static_cast<Eigen::Index>(total));
  int* outer = m.outerIndexPtr();
  outer[0] = 0;
  for (Eigen::Index a = 0; a < n; ++a) outer[a + 1] = outer[a] + entries[static_cast<std::size_t>(a)];
  return m;
}

// Rows [first, end) of `block` (the same rows, the others empty) into
// `whole`: the columns into its pattern, the values into `values` (its own,
// or another operator's of the same pattern).
void copy_rows(const SparseMatrix& block, std::size_t first, std::size_t end, SparseMatrix& whole, double* values) {
  const int* from = block.outerIndexPtr();
  const int* to = whole.outerIndexPtr();
  const auto begin = static_cast<std::size_t>(from[first]), stop = static_cast<std::size_t>(from[end]);
  if (stop - begin != static_cast<std::size_t>(to[end] - to[first]))
    throw std::logic_error("build_sph_operators_in_blocks: a block's rows do not have the counted entries");
  std::copy(block.innerIndexPtr() + begin, block.innerIndexPtr() + stop, whole.innerIndexPtr() + to[first]);
  std::copy(block.valuePtr() + begin, block.valuePtr() + stop, values + to[first]);
}

}  // namespace

SphOperators build_sph_operators_in_blocks(ParticleSet& particles, const OperatorOptions& kernel,
                                           PressureGradient gradient_form, VolumeRule volumes, const RowSplit& rows,
                                           std::size_t block_rows) {
  if (rows.rows() != 0 && rows.rows() != static_cast<Eigen::Index>(particles.size()))
    throw std::invalid_argument("build_sph_operators_in_blocks: the row split is not one of the particles");
  if (block_rows == 0) throw std::invalid_argument("build_sph_operators_in_blocks: blocks of no rows");
  const std::size_t n = particles.size();
  const auto first = rows.rows() != 0 ? static_cast<std::size_t>(rows.first()) : 0;
  const auto end = rows.rows() != 0 ? static_cast<std::size_t>(rows.end()) : n;
  NeighbourSearch search(particles, kernel.h_over_dx);
  const auto for_each_block = [&](auto&& build) {
    for (std::size_t b = first; b < end; b += block_rows) build(search.pairs(b, std::min(end, b + block_rows)));
  };
  if (volumes == VolumeRule::kernel_sum_if_non_uniform && !particles.uniform()) {
    for_each_block([&](const NeighbourPairs& pairs) { assign_kernel_sum_volumes(particles, pairs, kernel.h_over_dx); });
    if (rows.distributed()) rows.gather(particles.volume);  // the neighbours' V_b, from the ranks that own them
  }
  // Row a: its neighbours and its diagonal, where it carries equations.
  std::vector<int> entries = search.counts(first, end);
  for (std::size_t a = 0; a < n; ++a)
    entries[a] = a >= first && a < end && carries_equations(particles.kind[a]) ? entries[a] + 1 : 0;
  SphOperators ops;
  ops.laplacian = allocated_matrix(entries);
  std::vector<int>().swap(entries);
  const auto values = static_cast<std::size_t>(ops.laplacian.nonZeros());
  ops.divergence_x.resize(values);
  ops.divergence_y.resize(values);
  const bool three_d = particles.dimension() == 3;
  if (three_d) ops.divergence_z.resize(values);
  const bool symmetric = gradient_form == PressureGradient::symmetric;
  if (symmetric) {
    ops.symmetric_gradient_x.resize(values);
    ops.symmetric_gradient_y.resize(values);
    if (three_d) ops.symmetric_gradient_z.resize(values);
  }
  SparseMatrix& L = ops.laplacian;
  std::size_t pairs = 0, uncorrected = 0;
  for_each_block([&](NeighbourPairs block) {
    const std::size_t b0 = block.first_row, b1 = block.end_row;
    pairs += block.size();
    const RowOperators built = build_rows(particles, block, kernel, gradient_form);
    uncorrected += built.uncorrected_rows;
    copy_rows(built.laplacian, b0, b1, L, L.valuePtr());
    copy_rows(built.divergence.x, b0, b1, L, ops.divergence_x.data());
    copy_rows(built.divergence.y, b0, b1, L, ops.divergence_y.data());
    if (three_d) copy_rows(built.divergence.z, b0, b1, L, ops.divergence_z.data());
    if (symmetric) {
      copy_rows(built.symmetric_gradient.x, b0, b1, L, ops.symmetric_gradient_x.data());
      copy_rows(built.symmetric_gradient.y, b0, b1, L, ops.symmetric_gradient_y.data());
      if (three_d) copy_rows(built.symmetric_gradient.z, b0, b1, L, ops.symmetric_gradient_z.data());
    }
  });
  ops.pair_count = static_cast<std::size_t>(rows.sum(static_cast<double>(pairs)));
  ops.uncorrected_rows = static_cast<std::size_t>(rows.sum(static_cast<double>(uncorrected)));
  return ops;
}

}  // namespace eisph
