// Every linear SPH operator of a particle distribution, built in the order
// their inputs need. EISPH builds them once; the Lagrangian modes rebuild them
// each step.
//   1. neighbour pairs, with the pair smoothing length h_ab (neighbours/)
//   2. non-uniform distributions: the volumes of eq. 23, V_a = 1 / sum_b W_ab
//   3. L, the Morris / Cummins-Rudman Laplacian (eqs. 19, 20), from grad W
//      (kernel.laplacian_correction = "normalised": rows exact for |x - x_a|^2;
//      "consistent": also for linear fields; "quadratic": for every quadratic)
//   4. kernel.gradient_correction = "linear": grad W -> L_a grad W (Bonet & Lok)
//   5. D (eq. 17, also the conservative convection) and G (the difference
//      form, or the paper's symmetric eq. 16)
// Steps 3 and 5 write their values into one sparsity computed once from the
// pairs (operator_pattern.hpp); the difference G is D's matrices. Each step
// reads only its own row's pairs, so the rows can be built a block at a time
// (build_sph_operators_in_blocks, for a solver that needs no pairs after).
//
// By rows (several MPI ranks): each rank searches the pairs of its block of
// the particles alone (every particle is a candidate neighbour) and builds
// the operators' rows there; the other rows are empty. Every step above is
// row by row, so each row is the one the whole build gives, bit for bit; the
// volumes of eq. 23, which the rows read at the neighbours, are computed by
// blocks and gathered whole.
#pragma once

#include <cstddef>
#include <vector>

#include "linalg/row_split.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/operator_options.hpp"
#include "operators/sph_operators.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

// L, D and G share one pattern (operator_pattern.hpp), held once, by L: D
// and the symmetric G keep only their values in it, read through views
// (divergence(), gradient()) that stay valid as long as the SphOperators
// does (a move keeps them: the arrays do not move).
struct SphOperators {
  NeighbourPairs pairs;           // with the corrected gradients when asked (empty after release_pairs)
  std::size_t pair_count = 0;     // the pairs' number (of every rank), kept by release_pairs
  SparseMatrix laplacian;         // L, and the pattern
  std::vector<double> divergence_x, divergence_y;  // D's values, entry for entry of L's
  std::vector<double> divergence_z;                // a 3-D set's (else empty)
  std::vector<double> symmetric_gradient_x, symmetric_gradient_y;  // the paper's eq. 16 when asked for; empty otherwise
  std::vector<double> symmetric_gradient_z;                        // and a 3-D set's
  std::size_t uncorrected_rows = 0;  // gradient correction: rows left as they were (near-singular moments), every rank's

  SphOperators() = default;
  SphOperators(SphOperators&&) noexcept = default;
  SphOperators& operator=(SphOperators&&) noexcept = default;
  SphOperators(const SphOperators&) = delete;  // the views would read the original's values
  SphOperators& operator=(const SphOperators&) = delete;

  // D
  VectorOperatorView divergence() const {
    return {in_pattern(divergence_x), in_pattern(divergence_y), z_part(divergence_z)};
  }
  // G: the difference form is D's own values, not a copy of them.
  VectorOperatorView gradient() const {
    return symmetric_gradient_x.empty() ? divergence()
                                        : VectorOperatorView{in_pattern(symmetric_gradient_x), in_pattern(symmetric_gradient_y),
                                                             z_part(symmetric_gradient_z)};
  }
  // Frees the pairs (60 bytes each, 25 a particle on a lattice): a solver
  // whose particles never move needs only the matrices once they are built.
  void release_pairs() { pairs = NeighbourPairs{}; }

 private:
  Eigen::Map<const SparseMatrix> in_pattern(const std::vector<double>& values) const {
    return {laplacian.rows(), laplacian.cols(), laplacian.nonZeros(), laplacian.outerIndexPtr(),
            laplacian.innerIndexPtr(), values.data()};
  }
  SparseView z_part(const std::vector<double>& values) const {
    return values.empty() ? SparseView(no_operator()) : SparseView(in_pattern(values));
  }
};

// How step 2 treats the volumes: eq. 23 on non-uniform distributions (a
// lattice keeps dx^2, which eq. 23 reproduces in its interior), or keep
// whatever ParticleSet::volume holds (WCSPH: V = m / rho).
enum class VolumeRule { kernel_sum_if_non_uniform, keep };

// Step 2 alone: eq. 23 volumes on a non-uniform distribution (a lattice is
// left as it is). The Lagrangian methods call it once, at the start, and keep
// the masses m = rho V that follow.
void assign_initial_volumes(ParticleSet& particles, const OperatorOptions& kernel);

// rows: the particles whose rows this rank builds (default: all of them).
SphOperators build_sph_operators(ParticleSet& particles, const OperatorOptions& kernel,
                                 PressureGradient gradient_form,
                                 VolumeRule volumes = VolumeRule::kernel_sum_if_non_uniform, const RowSplit& rows = {});

// The same operators, bit for bit, without the pairs (SphOperators::pairs
// empty, as after release_pairs): the pairs are searched and used a block of
// block_rows rows at a time and dropped, so that the set-up holds the
// matrices and one block's pairs, not every pair (60 bytes a pair, 25-30 a
// particle: more than L, D and G together). The matrices are allocated once,
// from a count of every row's neighbours, and each block writes its rows into
// them. On a non-uniform distribution the volumes of eq. 23 take a first pass
// over the blocks, since every row reads them at its neighbours.
SphOperators build_sph_operators_in_blocks(ParticleSet& particles, const OperatorOptions& kernel,
                                           PressureGradient gradient_form,
                                           VolumeRule volumes = VolumeRule::kernel_sum_if_non_uniform,
                                           const RowSplit& rows = {}, std::size_t block_rows = 32768);

}  // namespace eisph
