#include "solver/anderson_acceleration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>

namespace eisph {

namespace {

// A contiguous run of history columns: [column, column + count) hold the
// pairs of ages [age, age + count).
struct Run {
  Eigen::Index column, age, count;
};

// The pairs' columns, oldest first: one run, or two when the ring wraps.
std::array<Run, 2> runs(Eigen::Index oldest, Eigen::Index pairs, Eigen::Index depth) {
  const Eigen::Index first = std::min(pairs, depth - oldest);
  return {Run{oldest, 0, first}, Run{0, first, pairs - first}};
}

// y -= columns [first, first + count) of H times c: four columns a pass over
// y (Eigen's column-major matrix-vector product streams y once per column
// panel and measured 3.8 times slower at 1.5e6 rows and 40 columns).
void subtract_combination(Eigen::Ref<Eigen::VectorXd> y, const Eigen::MatrixXd& H, Eigen::Index first,
                          const Eigen::Ref<const Eigen::VectorXd>& c) {
  Eigen::Index j = 0;
  for (; j + 4 <= c.size(); j += 4)
    y -= H.col(first + j) * c[j] + H.col(first + j + 1) * c[j + 1] + H.col(first + j + 2) * c[j + 2] +
         H.col(first + j + 3) * c[j + 3];
  for (; j < c.size(); ++j) y -= H.col(first + j) * c[j];
}

}  // namespace

AndersonAcceleration::AndersonAcceleration(int depth, double beta, Eigen::VectorXd weights, RowSplit split)
    : depth_(depth), beta_(beta), split_(split.rows() == weights.size() ? split : RowSplit::whole(weights.size())) {
  if (depth_ < 1 || !(beta_ > 0 && beta_ <= 1)) throw std::invalid_argument("Anderson acceleration: depth >= 1, beta in (0, 1]");
  if (split.rows() != 0 && split.rows() != weights.size())
    throw std::invalid_argument("Anderson acceleration: the split must have one row per unknown");
  weights_ = weights.segment(split_.first(), split_.size());
}

void AndersonAcceleration::restart() {
  clear_history();
  have_last_ = false;
}

void AndersonAcceleration::clear_history() {  // the columns stay allocated
  oldest_ = 0;
  pairs_ = 0;
  gram_.resize(0, 0);
  residual_norms_.clear();
}

void AndersonAcceleration::drop_oldest() {
  oldest_ = static_cast<int>(column(1));
  --pairs_;
  gram_ = Eigen::MatrixXd(gram_.bottomRightCorner(pairs_, pairs_));
}

Eigen::VectorXd AndersonAcceleration::next(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
  if (x.size() != split_.rows() || g.size() != split_.rows())
    throw std::invalid_argument("Anderson acceleration: the iterate's size does not match the weights");
  const Eigen::Index first = split_.first(), count = split_.size();
  const auto x_block = x.segment(first, count);
  Eigen::VectorXd f = g.segment(first, count) - x_block;
  Eigen::VectorXd rhs;
  if (have_last_) {
    if (df_.cols() == 0) {
      df_.resize(count, depth_);
      de_.resize(count, depth_);
    }
    const Eigen::VectorXd w_f = weights_.cwiseProduct(f);
    // A full window that has not reduced |f|_W by 10 %: start it again.
    const double f_norm = std::sqrt(split_.sum(f.dot(w_f)));
    if (pairs_ == depth_ && !(f_norm <= stagnation_ratio * residual_norms_.front())) {
      clear_history();
      ++stalled_windows_;
    }
    if (pairs_ == depth_) drop_oldest();
    residual_norms_.push_back(f_norm);
    if (static_cast<int>(residual_norms_.size()) > depth_) residual_norms_.pop_front();
    const Eigen::Index newest = column(pairs_);
    df_.col(newest) = f - f_last_;
    de_.col(newest) = (x_block - x_last_) + beta_ * df_.col(newest);
    ++pairs_;
    // The Gram matrix's new column dF^T W df_new and the right-hand side
    // dF^T W f, reduced over the ranks together.
    const Eigen::Index m = pairs_;
    const Eigen::VectorXd w_new = weights_.cwiseProduct(df_.col(newest));
    Eigen::VectorXd dots(2 * m);
    for (const Run& run : runs(oldest_, m, depth_)) {
      if (run.count == 0) continue;
      const auto history = df_.middleCols(run.column, run.count);
      dots.segment(run.age, run.count).noalias() = history.transpose() * w_new;
      dots.segment(m + run.age, run.count).noalias() = history.transpose() * w_f;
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
  while (pairs_ > 0) {
    const Eigen::Index m = pairs_;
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
    for (const Run& run : runs(oldest_, m, depth_))  // x_{k+1} -= dE gamma
      subtract_combination(next_block, de_, run.column, gamma.segment(run.age, run.count));
    break;
  }
  split_.gather(next);
  return next;
}

}  // namespace eisph
