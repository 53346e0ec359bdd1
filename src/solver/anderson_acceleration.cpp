#include "solver/anderson_acceleration.hpp"

#include <stdexcept>

#include <Eigen/Cholesky>

namespace eisph {

AndersonAcceleration::AndersonAcceleration(int depth, double beta, Eigen::VectorXd weights, RowSplit split)
    : depth_(depth), beta_(beta), split_(split.rows() == weights.size() ? split : RowSplit::whole(weights.size())) {
  if (depth_ < 1 || !(beta_ > 0 && beta_ <= 1)) throw std::invalid_argument("Anderson acceleration: depth >= 1, beta in (0, 1]");
  if (split.rows() != 0 && split.rows() != weights.size())
    throw std::invalid_argument("Anderson acceleration: the split must have one row per unknown");
  weights_ = weights.segment(split_.first(), split_.size());
}

void AndersonAcceleration::restart() {
  dx_.clear();
  df_.clear();
  gram_.resize(0, 0);
  have_last_ = false;
}

void AndersonAcceleration::drop_oldest() {
  dx_.pop_front();
  df_.pop_front();
  const auto m = static_cast<Eigen::Index>(df_.size());
  gram_ = Eigen::MatrixXd(gram_.bottomRightCorner(m, m));
}

Eigen::VectorXd AndersonAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  if (x.size() != split_.rows() || g.size() != split_.rows())
    throw std::invalid_argument("Anderson acceleration: the iterate's size does not match the weights");
  const Eigen::Index first = split_.first(), count = split_.size();
  const auto x_block = x.segment(first, count);
  Eigen::VectorXd f = g.segment(first, count) - x_block;
  // One pass over the history: the Gram matrix's new column dF^T W df_new
  // and the right-hand side dF^T W f, reduced over the ranks together.
  Eigen::VectorXd rhs;
  if (have_last_) {
    dx_.push_back(x_block - x_last_);
    df_.push_back(f - f_last_);
    if (static_cast<int>(df_.size()) > depth_) drop_oldest();
    const auto m = static_cast<Eigen::Index>(df_.size());
    Eigen::VectorXd dots(2 * m);
    const Eigen::VectorXd w_new = weights_.cwiseProduct(df_.back()), w_f = weights_.cwiseProduct(f);
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::VectorXd& df = df_[static_cast<std::size_t>(i)];
      dots[i] = df.dot(w_new);
      dots[m + i] = df.dot(w_f);
    }
    split_.sum(dots);
    Eigen::MatrixXd gram(m, m);
    if (m > 1) gram.topLeftCorner(m - 1, m - 1) = gram_;
    gram.col(m - 1) = dots.head(m);
    gram.row(m - 1) = dots.head(m).transpose();
    gram_ = std::move(gram);
    rhs = dots.tail(m);
  }
  x_last_ = x_block;
  f_last_ = f;
  have_last_ = true;
  Eigen::VectorXd next(x.size());
  auto next_block = next.segment(first, count);
  next_block = x_block + beta_ * f;
  while (!df_.empty()) {
    const auto m = static_cast<Eigen::Index>(df_.size());
    const double scale = gram_.diagonal().maxCoeff();
    Eigen::MatrixXd regularised = gram_;
    regularised.diagonal().array() += 1e-12 * scale;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(regularised);
    const Eigen::VectorXd d = ldlt.vectorD();
    // Too ill-conditioned (nearly dependent differences): drop the oldest pair.
    if (ldlt.info() != Eigen::Success || d.minCoeff() <= 1e-10 * d.maxCoeff()) {
      drop_oldest();
      rhs = Eigen::VectorXd(rhs.tail(m - 1));
      continue;
    }
    const Eigen::VectorXd gamma = ldlt.solve(rhs);
    for (Eigen::Index i = 0; i < m; ++i)
      next_block -= gamma[i] * (dx_[static_cast<std::size_t>(i)] + beta_ * df_[static_cast<std::size_t>(i)]);
    break;
  }
  split_.gather(next);
  return next;
}

}  // namespace eisph
