// Anderson acceleration of a fixed-point iteration x <- g(x) (Anderson 1965;
// Walker & Ni 2011, "type II" with mixing beta):
//   f_k = g(x_k) - x_k
//   gamma = argmin | f_k - dF gamma |,   dF = [f_{i+1} - f_i], dX = [x_{i+1} - x_i]  (the last m pairs)
//   x_{k+1} = x_k + beta f_k - (dX + beta dF) gamma
// For a linear g it is equivalent to GMRES on (I - g') x = g(0), so the few
// slowly converging modes of the iteration are removed together instead of
// one step at a time. The least-squares problem is solved through the Gram
// matrix dF^T W dF, kept up to date column by column (m dot products a step),
// with a relative regularisation; the oldest pair is dropped when the matrix
// is too ill-conditioned. W: a weight per unknown (the scaling of velocities
// and pressures), given once.
#pragma once

#include <deque>

#include <Eigen/Core>

namespace eisph {

class AndersonAcceleration {
 public:
  // depth m >= 1; beta in (0, 1]; weights: one per unknown (> 0).
  AndersonAcceleration(int depth, double beta, Eigen::VectorXd weights);

  // The next iterate from x_k and g(x_k).
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& g);
  // Forgets the history (the map g has changed, e.g. a new pseudo-time step).
  void restart();
  int history() const { return static_cast<int>(dx_.size()); }

 private:
  double dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const { return a.dot(weights_.cwiseProduct(b)); }
  void drop_oldest();

  int depth_;
  double beta_;
  Eigen::VectorXd weights_;
  std::deque<Eigen::VectorXd> dx_, df_;
  Eigen::MatrixXd gram_;  // dF^T W dF, in the order of df_
  Eigen::VectorXd x_last_, f_last_;
  bool have_last_ = false;
};

}  // namespace eisph
