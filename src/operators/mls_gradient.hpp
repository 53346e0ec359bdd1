// The gradient of particle fields at arbitrary points by a third-order
// moving-least-squares fit: the kernel-weighted least-squares fit of a cubic
// around the point, differentiated there,
//   grad phi(x) = sum_b (gx_b, gy_b) phi_b,
//   (gx_b, gy_b) = (P_x(0), P_y(0))^T M^{-1} P(x_b - x) V_b W(x - x_b),
//   P(d) = [1, d_x, d_y, d_x^2, d_x d_y, d_y^2, d_x^3, d_x^2 d_y, d_x d_y^2, d_y^3]
// exact for cubic fields, so the gradient's error is O(h^3). Over a one-sided
// support (a wall point, dummies excluded) the fit uses a support 1.5 times
// the kernel's, for enough points off the wall. Points whose fit is rank
// deficient get an empty row, listed in `failed`.
#pragma once

#include <vector>

#include "kernel/quartic_kernel.hpp"
#include "operators/mls_interpolation.hpp"
#include "operators/sph_operators.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

struct MlsGradient {
  SparseMatrix x, y;          // (points x particles)
  std::vector<int> failed;    // points left without a fit
};

// Uniform particle sets (one h); `excluded` particles take no part.
MlsGradient build_mls_gradient(const ParticleSet& particles, const QuarticKernel& kernel,
                               const std::vector<SamplePoint>& points, const std::vector<bool>& excluded = {});

}  // namespace eisph
