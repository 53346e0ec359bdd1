#include "operators/sph_operators.hpp"

#include <algorithm>

#include <cmath>
#include <vector>

#include "kernel/quartic_kernel.hpp"

namespace eisph {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Builds a matrix row by row: for each equation-carrying particle a and each
// pair (a, b), `entry(k, b)` returns the coefficients on phi_b (off-diagonal)
// and the one added to phi_a (diagonal).
// Row a scaled by row_scale[a] when given.
template <class PairCoefficients>
SparseMatrix assemble(const ParticleSet& particles, const NeighbourPairs& pairs,
                      PairCoefficients coefficients, const std::vector<double>* row_scale = nullptr) {
  const auto n = static_cast<Eigen::Index>(particles.size());
  Triplets triplets;
  triplets.reserve(pairs.size() + particles.size());
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (!carries_equations(particles.kind[a])) continue;
    double diagonal = 0;
    const double scale = row_scale ? (*row_scale)[a] : 1.0;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const int b = pairs.neighbour[k];
      const auto [off, diag] = coefficients(k, static_cast<std::size_t>(b));
      triplets.emplace_back(static_cast<int>(a), b, scale * off);
      diagonal += diag;
    }
    triplets.emplace_back(static_cast<int>(a), static_cast<int>(a), scale * diagonal);
  }
  SparseMatrix m(n, n);
  m.setFromTriplets(triplets.begin(), triplets.end());
  m.makeCompressed();
  return m;
}

struct Coefficients {
  double off, diag;
};

}  // namespace

VectorOperator build_divergence(const ParticleSet& particles, const NeighbourPairs& pairs) {
  const auto& V = particles.volume;
  return {
      assemble(particles, pairs, [&](std::size_t k, std::size_t b) {
        return Coefficients{V[b] * pairs.gx[k], -V[b] * pairs.gx[k]};
      }),
      assemble(particles, pairs, [&](std::size_t k, std::size_t b) {
        return Coefficients{V[b] * pairs.gy[k], -V[b] * pairs.gy[k]};
      }),
  };
}

VectorOperator build_symmetric_gradient(const ParticleSet& particles, const NeighbourPairs& pairs) {
  const auto& V = particles.volume;
  return {
      assemble(particles, pairs, [&](std::size_t k, std::size_t b) {
        return Coefficients{V[b] * pairs.gx[k], V[b] * pairs.gx[k]};
      }),
      assemble(particles, pairs, [&](std::size_t k, std::size_t b) {
        return Coefficients{V[b] * pairs.gy[k], V[b] * pairs.gy[k]};
      }),
  };
}

VectorOperator build_difference_gradient(const ParticleSet& particles, const NeighbourPairs& pairs) {
  return build_divergence(particles, pairs);
}

SparseMatrix build_laplacian(const ParticleSet& particles, const NeighbourPairs& pairs, double eta_over_h,
                             LaplacianCorrection correction) {
  const bool normalised = correction != LaplacianCorrection::none;
  const bool linear = correction == LaplacianCorrection::consistent;
  const auto& V = particles.volume;
  std::vector<double> scale(particles.size(), 1.0);
  const auto morris = [&](std::size_t k, std::size_t b) {
    // x_ab . grad_a W_ab = r dW/dr, so c = 2 V_b x_ab.grad W / (r^2 + eta^2) <= 0
    const double eta = eta_over_h * pairs.h[k];
    const double xdotg = pairs.rx[k] * pairs.gx[k] + pairs.ry[k] * pairs.gy[k];
    return 2.0 * V[b] * xdotg / (pairs.r[k] * pairs.r[k] + eta * eta);
  };
  // linear: c_ab + V_b mu_a . grad_a W_ab, mu_a = M_a^-T lambda_a, with
  // lambda_a = sum_b c_ab x_ab (the plain row on x and y) and M_a the moment
  // matrix of the corrected gradient, so the row vanishes on linear fields.
  std::vector<double> mu_x(particles.size(), 0.0), mu_y(particles.size(), 0.0);
  if (linear)
    for (std::size_t a = 0; a < particles.size(); ++a) {
      if (!carries_equations(particles.kind[a])) continue;
      double lx = 0, ly = 0, mxx = 0, mxy = 0, myx = 0, myy = 0;  // M_ij = sum V_b g_i (x_b - x_a)_j
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
        const auto b = static_cast<std::size_t>(pairs.neighbour[k]);
        const double c = morris(k, b);
        lx += c * pairs.rx[k];
        ly += c * pairs.ry[k];
        mxx -= V[b] * pairs.gx[k] * pairs.rx[k];
        mxy -= V[b] * pairs.gx[k] * pairs.ry[k];
        myx -= V[b] * pairs.gy[k] * pairs.rx[k];
        myy -= V[b] * pairs.gy[k] * pairs.ry[k];
      }
      const double det = mxx * myy - mxy * myx, trace = mxx + myy;
      if (!(std::abs(det) > 1e-3 * trace * trace)) continue;  // too one-sided: the plain row
      // mu = M^-T lambda
      mu_x[a] = (myy * lx - myx * ly) / det;
      mu_y[a] = (-mxy * lx + mxx * ly) / det;
    }
  // The row a of pair k is looked up only for the linear correction.
  const auto coefficient = [&](std::size_t k, std::size_t b) {
    if (!linear) return morris(k, b);
    const auto a = static_cast<std::size_t>(std::upper_bound(pairs.offset.begin(), pairs.offset.end(), k) - pairs.offset.begin() - 1);
    return morris(k, b) + V[b] * (mu_x[a] * pairs.gx[k] + mu_y[a] * pairs.gy[k]);
  };
  if (normalised)
    for (std::size_t a = 0; a < particles.size(); ++a) {
      if (!carries_equations(particles.kind[a])) continue;
      double moment = 0;  // (L |x - x_a|^2)_a = -sum_b c_ab r_ab^2
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k)
        moment -= coefficient(k, static_cast<std::size_t>(pairs.neighbour[k])) * pairs.r[k] * pairs.r[k];
      if (moment > 0) scale[a] = 4.0 / moment;
    }
  return assemble(
      particles, pairs,
      [&](std::size_t k, std::size_t b) {
        const double c = coefficient(k, b);
        return Coefficients{-c, c};
      },
      normalised ? &scale : nullptr);
}

void assign_kernel_sum_volumes(ParticleSet& particles, const NeighbourPairs& pairs, double h_over_dx) {
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (!carries_equations(particles.kind[a])) continue;
    double number_density = QuarticKernel(smoothing_length(particles, a, h_over_dx)).value(0.0);  // W_aa
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) number_density += pairs.w[k];
    particles.volume[a] = 1.0 / number_density;
  }
}

std::size_t correct_kernel_gradients(const ParticleSet& particles, NeighbourPairs& pairs) {
  const auto& V = particles.volume;
  std::size_t uncorrected = 0;
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (!carries_equations(particles.kind[a])) continue;
    // M = sum_b V_b grad_a W_ab (x) (x_b - x_a), x_b - x_a = -x_ab
    double mxx = 0, mxy = 0, myx = 0, myy = 0;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const double vb = V[static_cast<std::size_t>(pairs.neighbour[k])];
      mxx -= vb * pairs.gx[k] * pairs.rx[k];
      mxy -= vb * pairs.gx[k] * pairs.ry[k];
      myx -= vb * pairs.gy[k] * pairs.rx[k];
      myy -= vb * pairs.gy[k] * pairs.ry[k];
    }
    const double det = mxx * myy - mxy * myx, trace = mxx + myy;
    if (!(std::abs(det) > 1e-3 * trace * trace)) {
      ++uncorrected;
      continue;
    }
    // L = M^{-1}
    const double lxx = myy / det, lxy = -mxy / det, lyx = -myx / det, lyy = mxx / det;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const double gx = pairs.gx[k], gy = pairs.gy[k];
      pairs.gx[k] = lxx * gx + lxy * gy;
      pairs.gy[k] = lyx * gx + lyy * gy;
    }
  }
  return uncorrected;
}

}  // namespace eisph
