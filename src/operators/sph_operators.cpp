#include "operators/sph_operators.hpp"

#include <vector>

namespace eisph {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Builds a matrix row by row: for each equation-carrying particle a and each
// pair (a, b), `entry(k, b)` returns the coefficients on phi_b (off-diagonal)
// and the one added to phi_a (diagonal).
template <class PairCoefficients>
SparseMatrix assemble(const ParticleSet& particles, const NeighbourPairs& pairs,
                      PairCoefficients coefficients) {
  const auto n = static_cast<Eigen::Index>(particles.size());
  Triplets triplets;
  triplets.reserve(pairs.size() + particles.size());
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (!carries_equations(particles.kind[a])) continue;
    double diagonal = 0;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const int b = pairs.neighbour[k];
      const auto [off, diag] = coefficients(k, static_cast<std::size_t>(b));
      triplets.emplace_back(static_cast<int>(a), b, off);
      diagonal += diag;
    }
    triplets.emplace_back(static_cast<int>(a), static_cast<int>(a), diagonal);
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

SparseMatrix build_laplacian(const ParticleSet& particles, const NeighbourPairs& pairs, double eta) {
  const auto& V = particles.volume;
  const double eta2 = eta * eta;
  return assemble(particles, pairs, [&](std::size_t k, std::size_t b) {
    // x_ab . grad_a W_ab = r dW/dr, so c = 2 V_b x_ab.grad W / (r^2 + eta^2) <= 0
    const double xdotg = pairs.rx[k] * pairs.gx[k] + pairs.ry[k] * pairs.gy[k];
    const double c = 2.0 * V[b] * xdotg / (pairs.r[k] * pairs.r[k] + eta2);
    return Coefficients{-c, c};
  });
}

}  // namespace eisph
