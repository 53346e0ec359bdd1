#include "operators/operator_set.hpp"

#include <stdexcept>

#include "operators/operator_pattern.hpp"

namespace eisph {

void assign_initial_volumes(ParticleSet& particles, const OperatorOptions& kernel) {
  if (particles.uniform()) return;
  assign_kernel_sum_volumes(particles, find_neighbour_pairs(particles, kernel.h_over_dx), kernel.h_over_dx);
}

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
  const OperatorPattern pattern(particles, ops.pairs);
  ops.laplacian = build_laplacian(particles, ops.pairs, pattern, kernel.eta_over_h, kernel.laplacian_correction);
  if (kernel.gradient_correction == GradientCorrection::linear)
    ops.uncorrected_rows =
        static_cast<std::size_t>(rows.sum(static_cast<double>(correct_kernel_gradients(particles, ops.pairs))));
  ops.divergence = build_divergence(particles, ops.pairs, pattern);
  // The difference gradient's matrices are the divergence's (sph_operators.hpp).
  if (gradient_form == PressureGradient::symmetric)
    ops.symmetric_gradient = build_symmetric_gradient(particles, ops.pairs, pattern);
  return ops;
}

}  // namespace eisph
