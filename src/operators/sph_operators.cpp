#include "operators/sph_operators.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "kernel/quartic_kernel.hpp"
#include "operators/operator_pattern.hpp"

namespace eisph {

bool same_pattern(const SparseView& a, const SparseView& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros() || !a.isCompressed() ||
      !b.isCompressed())
    return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

const SparseMatrix& no_operator() {
  static const SparseMatrix none;
  return none;
}

SparseMatrix compressed_matrix(Eigen::Index rows, Eigen::Index cols, const std::vector<int>& outer,
                               const std::vector<int>& inner, const std::vector<double>& values) {
  if (outer.size() != static_cast<std::size_t>(rows) + 1 || values.size() != inner.size() ||
      outer.back() != static_cast<int>(inner.size()))
    throw std::invalid_argument("compressed_matrix: arrays of inconsistent sizes");
  SparseMatrix m(rows, cols);
  m.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), m.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), m.innerIndexPtr());
  std::copy(values.begin(), values.end(), m.valuePtr());
  return m;
}

namespace {

// Builds a matrix in the pairs' common pattern: for each equation-carrying
// particle a and each pair (a, b), `coefficients(k, b)` returns the
// coefficient on phi_b (off-diagonal) and the one added to phi_a (diagonal).
template <class PairCoefficients>
SparseMatrix assemble(const ParticleSet& particles, const NeighbourPairs& pairs, const OperatorPattern& pattern,
                      PairCoefficients coefficients) {
  std::vector<double> values(pattern.entries());
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (!has_row(particles, pairs, a)) continue;
    double diagonal = 0;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const auto [off, diag] = coefficients(k, static_cast<std::size_t>(pairs.neighbour[k]));
      values[static_cast<std::size_t>(pattern.slot(k))] = off;
      diagonal += diag;
    }
    values[static_cast<std::size_t>(pattern.diagonal(a))] = diagonal;
  }
  return pattern.matrix(values);
}

struct Coefficients {
  double off, diag;
};

// A 3-D set's pairs carry z components (neighbours/neighbour_pairs.hpp).
bool three_dimensional(const ParticleSet& particles, const NeighbourPairs& pairs) {
  if (particles.dimension() != 3) return false;
  if (pairs.rz.size() != pairs.size() || pairs.gz.size() != pairs.size())
    throw std::invalid_argument("SPH operators: the pairs of a 3-D particle set have no z components");
  return true;
}

}  // namespace

VectorOperator build_divergence(const ParticleSet& particles, const NeighbourPairs& pairs) {
  return build_divergence(particles, pairs, OperatorPattern(particles, pairs));
}

VectorOperator build_divergence(const ParticleSet& particles, const NeighbourPairs& pairs,
                                const OperatorPattern& pattern) {
  const auto& V = particles.volume;
  const auto part = [&](const std::vector<double>& g) {
    return assemble(particles, pairs, pattern,
                    [&](std::size_t k, std::size_t b) { return Coefficients{V[b] * g[k], -V[b] * g[k]}; });
  };
  return {part(pairs.gx), part(pairs.gy), three_dimensional(particles, pairs) ? part(pairs.gz) : SparseMatrix()};
}

VectorOperator build_symmetric_gradient(const ParticleSet& particles, const NeighbourPairs& pairs) {
  return build_symmetric_gradient(particles, pairs, OperatorPattern(particles, pairs));
}

VectorOperator build_symmetric_gradient(const ParticleSet& particles, const NeighbourPairs& pairs,
                                        const OperatorPattern& pattern) {
  const auto& V = particles.volume;
  const auto part = [&](const std::vector<double>& g) {
    return assemble(particles, pairs, pattern,
                    [&](std::size_t k, std::size_t b) { return Coefficients{V[b] * g[k], V[b] * g[k]}; });
  };
  return {part(pairs.gx), part(pairs.gy), three_dimensional(particles, pairs) ? part(pairs.gz) : SparseMatrix()};
}

VectorOperator build_difference_gradient(const ParticleSet& particles, const NeighbourPairs& pairs) {
  return build_divergence(particles, pairs);
}

namespace {

// The Bonet-Lok moment matrix of row a, M_ij = sum_b V_b (grad_a W_ab)_i (x_b - x_a)_j,
// and its inverse; false where it is near-singular (a particle with too few
// neighbours on one side).
struct Moment {
  double xx, xy, yx, yy;
};
bool inverse_moment(const ParticleSet& particles, const NeighbourPairs& pairs, std::size_t a, Moment& inverse) {
  const auto& V = particles.volume;
  double mxx = 0, mxy = 0, myx = 0, myy = 0;
  for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
    const double vb = V[static_cast<std::size_t>(pairs.neighbour[k])];
    mxx -= vb * pairs.gx[k] * pairs.rx[k];
    mxy -= vb * pairs.gx[k] * pairs.ry[k];
    myx -= vb * pairs.gy[k] * pairs.rx[k];
    myy -= vb * pairs.gy[k] * pairs.ry[k];
  }
  const double det = mxx * myy - mxy * myx, trace = mxx + myy;
  if (!(std::abs(det) > 1e-3 * trace * trace)) return false;
  inverse = {myy / det, -mxy / det, -myx / det, mxx / det};
  return true;
}

// c_k -> c_k + V_b lambda . M^-1 grad_a W_ab over the pairs k of row a, with
// lambda = sum_b c_k x_ab: the row then vanishes on linear fields.
void remove_first_moment(const ParticleSet& particles, const NeighbourPairs& pairs, std::size_t a,
                         const Moment& inverse, double* c) {
  const auto& V = particles.volume;
  const std::size_t begin = pairs.offset[a], end = pairs.offset[a + 1];
  double lx = 0, ly = 0;
  for (std::size_t k = begin; k < end; ++k) {
    lx += c[k - begin] * pairs.rx[k];
    ly += c[k - begin] * pairs.ry[k];
  }
  for (std::size_t k = begin; k < end; ++k) {
    const double vb = V[static_cast<std::size_t>(pairs.neighbour[k])];
    const double gx = inverse.xx * pairs.gx[k] + inverse.xy * pairs.gy[k];  // M^-1 grad W
    const double gy = inverse.yx * pairs.gx[k] + inverse.yy * pairs.gy[k];
    c[k - begin] += vb * (lx * gx + ly * gy);
  }
}

// The second moments of a row, S_ij = sum_b c_ab (x_ab)_i (x_ab)_j: the row
// gives -S_xx, -2 S_xy, -S_yy on x^2, 2xy, y^2 about x_a (when it vanishes on
// linear fields).
struct SecondMoment {
  double xx = 0, xy = 0, yy = 0;
};
SecondMoment second_moment(const NeighbourPairs& pairs, std::size_t a, const double* c) {
  SecondMoment s;
  for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
    const double ck = c[k - pairs.offset[a]];
    s.xx += ck * pairs.rx[k] * pairs.rx[k];
    s.xy += ck * pairs.rx[k] * pairs.ry[k];
    s.yy += ck * pairs.ry[k] * pairs.ry[k];
  }
  return s;
}

}  // namespace

namespace {

// The 3-D moment matrix of row a, M_ij = sum_b V_b (grad_a W_ab)_i (x_b - x_a)_j,
// and its inverse; false where it is near-singular (|det| below 1e-3 of the
// cube of its trace over 3, the 2-D test's measure in three dimensions).
bool inverse_moment_3d(const ParticleSet& particles, const NeighbourPairs& pairs, std::size_t a, Eigen::Matrix3d& inverse) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
    const double vb = particles.volume[static_cast<std::size_t>(pairs.neighbour[k])];
    const Eigen::Vector3d g(pairs.gx[k], pairs.gy[k], pairs.gz[k]), x(pairs.rx[k], pairs.ry[k], pairs.rz[k]);
    m -= vb * g * x.transpose();
  }
  const double det = m.determinant(), third = m.trace() / 3;
  if (!(std::abs(det) > 1e-3 * std::abs(third * third * third))) return false;
  inverse = m.inverse();
  return true;
}

Eigen::Vector3d separation(const NeighbourPairs& pairs, std::size_t k) { return {pairs.rx[k], pairs.ry[k], pairs.rz[k]}; }

// c_k -> c_k + V_b lambda . M^-1 grad_a W_ab, lambda = sum_b c_k x_ab (3-D remove_first_moment).
void remove_first_moment_3d(const ParticleSet& particles, const NeighbourPairs& pairs, std::size_t a,
                            const Eigen::Matrix3d& inverse, double* c) {
  const std::size_t begin = pairs.offset[a], end = pairs.offset[a + 1];
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
  for (std::size_t k = begin; k < end; ++k) lambda += c[k - begin] * separation(pairs, k);
  const Eigen::Vector3d mu = inverse.transpose() * lambda;  // lambda . M^-1 g = (M^-T lambda) . g
  for (std::size_t k = begin; k < end; ++k) {
    const double vb = particles.volume[static_cast<std::size_t>(pairs.neighbour[k])];
    c[k - begin] += vb * (mu.x() * pairs.gx[k] + mu.y() * pairs.gy[k] + mu.z() * pairs.gz[k]);
  }
}

// The six second moments (xx, yy, zz, xy, xz, yz) of sum_b c_ab x_ab x_ab^T.
Eigen::Matrix<double, 6, 1> second_moments_3d(const NeighbourPairs& pairs, std::size_t a, const double* c) {
  Eigen::Matrix<double, 6, 1> s = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
    const double ck = c[k - pairs.offset[a]];
    const Eigen::Vector3d x = separation(pairs, k);
    s += ck * (Eigen::Matrix<double, 6, 1>() << x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), x.x() * x.y(),
               x.x() * x.z(), x.y() * x.z())
                  .finished();
  }
  return s;
}

// A 3-D row of L corrected as the header says for 2-D: consistent, the first
// moment removed with the 3 x 3 M^-1, then normalised to L |x - x_a|^2 = 6;
// quadratic, c_ab -> c_ab e_ab^T B_a e_ab with the six parts of the
// symmetric B_a each made exact for linear fields, and B_a from
// L x^2 = L y^2 = L z^2 = 2, L xy = L xz = L yz = 0 (a 6 x 6 system; a
// near-singular one falls back to consistent); normalised alone the scaling.
void correct_row_3d(const ParticleSet& particles, const NeighbourPairs& pairs, std::size_t a,
                    LaplacianCorrection correction, double* row, std::vector<double> (&basis)[6]) {
  const std::size_t begin = pairs.offset[a], n = pairs.offset[a + 1] - begin;
  Eigen::Matrix3d inverse;
  const bool linear = correction != LaplacianCorrection::normalised && inverse_moment_3d(particles, pairs, a, inverse);
  if (correction == LaplacianCorrection::quadratic && linear) {
    Eigen::Matrix<double, 6, 6> m;
    for (int j = 0; j < 6; ++j) {
      basis[j].resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d e = separation(pairs, begin + i) / pairs.r[begin + i];
        const double part = j == 0 ? e.x() * e.x() : j == 1 ? e.y() * e.y() : j == 2 ? e.z() * e.z()
                          : j == 3 ? 2 * e.x() * e.y() : j == 4 ? 2 * e.x() * e.z() : 2 * e.y() * e.z();
        basis[j][i] = row[i] * part;
      }
      remove_first_moment_3d(particles, pairs, a, inverse, basis[j].data());
      m.col(j) = second_moments_3d(pairs, a, basis[j].data());
    }
    Eigen::Matrix<double, 6, 1> rhs;
    rhs << -2, -2, -2, 0, 0, 0;
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(m);
    const double size = m.cwiseAbs().maxCoeff();
    if (lu.rank() == 6 && std::abs(lu.determinant()) > 1e-12 * std::pow(size, 6)) {
      const Eigen::Matrix<double, 6, 1> beta = lu.solve(rhs);
      for (std::size_t i = 0; i < n; ++i) {
        double value = 0;
        for (int j = 0; j < 6; ++j) value += beta[j] * basis[j][i];
        row[i] = value;
      }
      return;
    }
    // a near-singular tensor system: the consistent row below
  }
  if (linear) remove_first_moment_3d(particles, pairs, a, inverse, row);
  double moment = 0;  // -sum_b c_ab r_ab^2
  for (std::size_t i = 0; i < n; ++i) moment -= row[i] * pairs.r[begin + i] * pairs.r[begin + i];
  if (moment > 0)
    for (std::size_t i = 0; i < n; ++i) row[i] *= 6.0 / moment;
}

}  // namespace

SparseMatrix build_laplacian(const ParticleSet& particles, const NeighbourPairs& pairs, double eta_over_h,
                             LaplacianCorrection correction) {
  return build_laplacian(particles, pairs, OperatorPattern(particles, pairs), eta_over_h, correction);
}

SparseMatrix build_laplacian(const ParticleSet& particles, const NeighbourPairs& pairs, const OperatorPattern& pattern,
                             double eta_over_h, LaplacianCorrection correction) {
  const auto& V = particles.volume;
  const bool three_d = three_dimensional(particles, pairs);
  // c_ab, the coefficient of (phi_a - phi_b) in row a, pair by pair: first the
  // Morris one, x_ab . grad_a W_ab = r dW/dr, so c = 2 V_b x_ab.grad W / (r^2 + eta^2) <= 0.
  std::vector<double> c(pairs.size());
  for (std::size_t a = 0; a < particles.size(); ++a)
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const double eta = eta_over_h * pairs.h[k];
      double xdotg = pairs.rx[k] * pairs.gx[k] + pairs.ry[k] * pairs.gy[k];
      if (three_d) xdotg += pairs.rz[k] * pairs.gz[k];
      c[k] = 2.0 * V[static_cast<std::size_t>(pairs.neighbour[k])] * xdotg / (pairs.r[k] * pairs.r[k] + eta * eta);
    }
  std::vector<double> basis[3];  // quadratic: the row's three tensor parts, one row at a time
  std::vector<double> basis_3d[6];
  if (correction != LaplacianCorrection::none)
    for (std::size_t a = 0; a < particles.size(); ++a) {
      if (!has_row(particles, pairs, a)) continue;
      const std::size_t begin = pairs.offset[a], n = pairs.offset[a + 1] - begin;
      if (n == 0) continue;
      double* row = c.data() + begin;
      if (three_d) {
        correct_row_3d(particles, pairs, a, correction, row, basis_3d);
        continue;
      }
      Moment inverse{};
      const bool linear = correction != LaplacianCorrection::normalised && inverse_moment(particles, pairs, a, inverse);
      if (correction == LaplacianCorrection::quadratic && linear) {
        // c_ab -> c_ab e_ab^T B_a e_ab (e_ab = x_ab / r_ab), B_a symmetric:
        // c_ab (B_xx e_x^2 + 2 B_xy e_x e_y + B_yy e_y^2), each part made exact
        // for linear fields, and B_a from L(x^2, 2xy, y^2) = (2, 0, 2).
        SecondMoment s[3];
        for (int j = 0; j < 3; ++j) {
          basis[j].resize(n);
          for (std::size_t i = 0; i < n; ++i) {
            const std::size_t k = begin + i;
            const double ex = pairs.rx[k] / pairs.r[k], ey = pairs.ry[k] / pairs.r[k];
            basis[j][i] = row[i] * (j == 0 ? ex * ex : j == 1 ? 2 * ex * ey : ey * ey);
          }
          remove_first_moment(particles, pairs, a, inverse, basis[j].data());
          s[j] = second_moment(pairs, a, basis[j].data());
        }
        // sum_j beta_j (S_xx, S_xy, S_yy)^j = (-2, 0, -2), by Cramer's rule.
        const double m[3][3] = {{s[0].xx, s[1].xx, s[2].xx}, {s[0].xy, s[1].xy, s[2].xy}, {s[0].yy, s[1].yy, s[2].yy}};
        const double rhs[3] = {-2, 0, -2};
        const auto det3 = [](const double (&q)[3][3]) {
          return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) - q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
                 q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
        };
        const double det = det3(m);
        const double size = std::abs(m[0][0]) + std::abs(m[2][2]) + std::abs(m[1][1]);
        if (std::abs(det) > 1e-6 * size * size * size) {
          double beta[3];
          for (int j = 0; j < 3; ++j) {
            double q[3][3];
            for (int r = 0; r < 3; ++r)
              for (int col = 0; col < 3; ++col) q[r][col] = col == j ? rhs[r] : m[r][col];
            beta[j] = det3(q) / det;
          }
          for (std::size_t i = 0; i < n; ++i) row[i] = beta[0] * basis[0][i] + beta[1] * basis[1][i] + beta[2] * basis[2][i];
          continue;
        }
        // a near-singular tensor system: the consistent row below
      }
      if (linear) remove_first_moment(particles, pairs, a, inverse, row);
      // normalised: (L |x - x_a|^2)_a = -sum_b c_ab r_ab^2 = 4
      const SecondMoment s = second_moment(pairs, a, row);
      const double moment = -(s.xx + s.yy);
      if (moment > 0)
        for (std::size_t i = 0; i < n; ++i) row[i] *= 4.0 / moment;
    }
  return assemble(particles, pairs, pattern, [&](std::size_t k, std::size_t) { return Coefficients{-c[k], c[k]}; });
}

void assign_kernel_sum_volumes(ParticleSet& particles, const NeighbourPairs& pairs, double h_over_dx) {
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (!has_row(particles, pairs, a)) continue;
    double number_density = QuarticKernel(smoothing_length(particles, a, h_over_dx), particles.dimension()).value(0.0);  // W_aa
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) number_density += pairs.w[k];
    particles.volume[a] = 1.0 / number_density;
  }
}

std::size_t correct_kernel_gradients(const ParticleSet& particles, NeighbourPairs& pairs) {
  std::size_t uncorrected = 0;
  if (three_dimensional(particles, pairs)) {
    for (std::size_t a = 0; a < particles.size(); ++a) {
      if (!has_row(particles, pairs, a)) continue;
      Eigen::Matrix3d L;
      if (!inverse_moment_3d(particles, pairs, a, L)) {
        ++uncorrected;
        continue;
      }
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
        const Eigen::Vector3d g = L * Eigen::Vector3d(pairs.gx[k], pairs.gy[k], pairs.gz[k]);
        pairs.gx[k] = g.x();
        pairs.gy[k] = g.y();
        pairs.gz[k] = g.z();
      }
    }
    return uncorrected;
  }
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (!has_row(particles, pairs, a)) continue;
    Moment L;  // M^{-1}, M = sum_b V_b grad_a W_ab (x) (x_b - x_a)
    if (!inverse_moment(particles, pairs, a, L)) {
      ++uncorrected;
      continue;
    }
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const double gx = pairs.gx[k], gy = pairs.gy[k];
      pairs.gx[k] = L.xx * gx + L.xy * gy;
      pairs.gy[k] = L.yx * gx + L.yy * gy;
    }
  }
  return uncorrected;
}

}  // namespace eisph
