#include "solver/steady_newton.hpp"

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>

namespace eisph {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

void add_block(Triplets& t, const SparseMatrix& block, Eigen::Index row0, Eigen::Index col0) {
  for (Eigen::Index r = 0; r < block.outerSize(); ++r)
    for (SparseMatrix::InnerIterator it(block, r); it; ++it)
      t.emplace_back(static_cast<int>(row0 + it.row()), static_cast<int>(col0 + it.col()), it.value());
}

SparseMatrix rows_of(const std::vector<int>& particles, Eigen::Index n) {
  Triplets t;
  for (std::size_t k = 0; k < particles.size(); ++k) t.emplace_back(static_cast<int>(k), particles[k], 1.0);
  SparseMatrix s(static_cast<Eigen::Index>(particles.size()), n);
  s.setFromTriplets(t.begin(), t.end());
  return s;
}

}  // namespace

SteadyNewton::SteadyNewton(const ParticleSet& particles, const SparseMatrix& laplacian, const VectorOperator& divergence,
                           const VectorOperator& gradient, const BoundaryConditions& boundary, SteadyEquations equations,
                           Eigen::VectorXd mean_weights)
    : L_(laplacian), D_(divergence), G_(gradient), boundary_(boundary), eq_(equations), mean_weights_(std::move(mean_weights)) {
  const auto n = static_cast<Eigen::Index>(particles.size());
  const auto& momentum = boundary.momentum_particles();
  const auto& unknowns = boundary.unknown_particles();
  m_ = static_cast<Eigen::Index>(momentum.size());
  np_ = static_cast<Eigen::Index>(unknowns.size());
  S_M_ = rows_of(momentum, n);
  fluid_row_ = Eigen::VectorXd::Zero(np_);
  for (Eigen::Index k = 0; k < np_; ++k)
    if (particles.kind[static_cast<std::size_t>(unknowns[static_cast<std::size_t>(k)])] == ParticleKind::fluid) fluid_row_[k] = 1.0;
  wall_row_ = Eigen::VectorXd::Ones(np_) - fluid_row_;
  const SparseMatrix& S_U = boundary.unknown_rows();
  S_fluid_ = fluid_row_.asDiagonal() * S_U;
  S_wall_ = wall_row_.asDiagonal() * S_U;
  const SparseMatrix& E = boundary.velocity_prolongation();
  const SparseMatrix& P = boundary.pressure_prolongation();
  Gx_M_ = (S_M_ * G_.x * P / eq_.rho).pruned();
  Gy_M_ = (S_M_ * G_.y * P / eq_.rho).pruned();
  Dx_f_ = (eq_.rho * (S_fluid_ * D_.x * E)).pruned();
  Dy_f_ = (eq_.rho * (S_fluid_ * D_.y * E)).pruned();
  // B = E S_M: the homogeneous velocity rule (prescribed 0, dummies by their rule).
  const SparseMatrix B = E * S_M_;
  const SparseMatrix Q = L_ - D_.x * B * G_.x - D_.y * B * G_.y;
  Lp_ = std::getenv("EISPH_NEWTON_NARROW") ? SparseMatrix((-eq_.tau * (S_fluid_ * L_ * P) - S_wall_ * L_ * P).pruned())
                                           : SparseMatrix((-eq_.tau * (S_fluid_ * Q * P) - S_wall_ * L_ * P).pruned());
  L_E_ = (-eq_.nu * (S_M_ * L_ * E)).pruned();
}

Eigen::VectorXd SteadyNewton::residual(const Eigen::VectorXd& u, const Eigen::VectorXd& v, const Eigen::VectorXd& p) const {
  const bool closed = mean_weights_.size() > 0;
  Eigen::VectorXd r(2 * m_ + np_ + (closed ? 1 : 0));
  const Eigen::VectorXd gx = G_.x * p, gy = G_.y * p;
  r.head(m_) = S_M_ * (-eq_.nu * (L_ * u) + D_.x * u.cwiseProduct(u) + D_.y * v.cwiseProduct(u) + gx / eq_.rho);
  r.segment(m_, m_) = S_M_ * (-eq_.nu * (L_ * v) + D_.x * u.cwiseProduct(v) + D_.y * v.cwiseProduct(v) + gy / eq_.rho);
  r.head(m_).array() -= eq_.force_x;
  r.segment(m_, m_).array() -= eq_.force_y;
  Eigen::VectorXd bgx = gx, bgy = gy;
  boundary_.apply_homogeneous(bgx, bgy);
  const Eigen::VectorXd lp = L_ * p;
  r.segment(2 * m_, np_) = S_fluid_ * (eq_.rho * (D_.x * u + D_.y * v) - eq_.tau * (lp - D_.x * bgx - D_.y * bgy)) -
                           S_wall_ * lp - c_ * (fluid_row_ + wall_row_ / eq_.t_ref);
  if (closed) r[2 * m_ + np_] = mean_weights_.dot(boundary_.unknown_rows() * p);
  return r;
}

double SteadyNewton::step(Eigen::VectorXd& u, Eigen::VectorXd& v, Eigen::VectorXd& p) {
  const bool closed = mean_weights_.size() > 0;
  const Eigen::VectorXd r = residual(u, v, p);
  const SparseMatrix& E = boundary_.velocity_prolongation();
  // Convection's derivative: d/du [Dx(u u) + Dy(v u)] = Dx diag(2u) + Dy diag(v), and so on.
  const auto conv = [&](const SparseMatrix& D, const Eigen::VectorXd& w) { return SparseMatrix(S_M_ * (D * w.asDiagonal()) * E); };
  const Eigen::VectorXd u2 = 2 * u, v2 = 2 * v;
  const SparseMatrix Juu = L_E_ + conv(D_.x, u2) + conv(D_.y, v);
  const SparseMatrix Juv = conv(D_.y, u);
  const SparseMatrix Jvu = conv(D_.x, v);
  const SparseMatrix Jvv = L_E_ + conv(D_.x, u) + conv(D_.y, v2);
  Triplets t;
  t.reserve(static_cast<std::size_t>(Juu.nonZeros() * 4 + Gx_M_.nonZeros() * 2 + Dx_f_.nonZeros() * 2 + Lp_.nonZeros() + 2 * np_));
  add_block(t, Juu, 0, 0);
  add_block(t, Juv, 0, m_);
  add_block(t, Jvu, m_, 0);
  add_block(t, Jvv, m_, m_);
  add_block(t, Gx_M_, 0, 2 * m_);
  add_block(t, Gy_M_, m_, 2 * m_);
  add_block(t, Dx_f_, 2 * m_, 0);
  add_block(t, Dy_f_, 2 * m_, m_);
  add_block(t, Lp_, 2 * m_, 2 * m_);
  const Eigen::Index size = r.size();
  if (closed) {
    for (Eigen::Index k = 0; k < np_; ++k) {
      t.emplace_back(static_cast<int>(2 * m_ + k), static_cast<int>(size - 1), -(fluid_row_[k] + wall_row_[k] / eq_.t_ref));
      if (mean_weights_[k] != 0) t.emplace_back(static_cast<int>(size - 1), static_cast<int>(2 * m_ + k), mean_weights_[k]);
    }
  }
  Eigen::SparseMatrix<double> J(size, size);
  J.setFromTriplets(t.begin(), t.end());
  J.makeCompressed();
  jacobian_nonzeros_ = static_cast<std::size_t>(J.nonZeros());
  const auto start = std::chrono::steady_clock::now();
  Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(J);
  if (lu.info() != Eigen::Success) throw std::runtime_error("steady Newton: the Jacobian's LU failed");
  const Eigen::VectorXd minus_r = -r;
  const Eigen::VectorXd delta = lu.solve(minus_r);
  factorisation_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Eigen::VectorXd uM = S_M_ * u + delta.head(m_), vM = S_M_ * v + delta.segment(m_, m_);
  u = E * uM + boundary_.velocity_offset_u();
  v = E * vM + boundary_.velocity_offset_v();
  p += boundary_.pressure_prolongation() * delta.segment(2 * m_, np_);
  if (closed) c_ += delta[size - 1];
  return r.norm();
}

}  // namespace eisph
