#include "operators/operator_set.hpp"

#include "operators/operator_pattern.hpp"

namespace eisph {

void assign_initial_volumes(ParticleSet& particles, const OperatorOptions& kernel) {
  if (particles.uniform()) return;
  assign_kernel_sum_volumes(particles, find_neighbour_pairs(particles, kernel.h_over_dx), kernel.h_over_dx);
}

SphOperators build_sph_operators(ParticleSet& particles, const OperatorOptions& kernel,
                                 PressureGradient gradient_form, VolumeRule volumes) {
  SphOperators ops;
  ops.pairs = find_neighbour_pairs(particles, kernel.h_over_dx);
  ops.pair_count = ops.pairs.size();
  if (volumes == VolumeRule::kernel_sum_if_non_uniform && !particles.uniform())
    assign_kernel_sum_volumes(particles, ops.pairs, kernel.h_over_dx);
  const OperatorPattern pattern(particles, ops.pairs);
  ops.laplacian = build_laplacian(particles, ops.pairs, pattern, kernel.eta_over_h, kernel.laplacian_correction);
  if (kernel.gradient_correction == GradientCorrection::linear)
    ops.uncorrected_rows = correct_kernel_gradients(particles, ops.pairs);
  ops.divergence = build_divergence(particles, ops.pairs, pattern);
  // The difference gradient's matrices are the divergence's (sph_operators.hpp).
  if (gradient_form == PressureGradient::symmetric)
    ops.symmetric_gradient = build_symmetric_gradient(particles, ops.pairs, pattern);
  return ops;
}

}  // namespace eisph
