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
//
// A full history that no longer reduces the residual is cleared (restarted
// Anderson, as restarted GMRES): when |f_k|_W > 0.9 |f_{k-m}|_W, the pairs
// span directions that stopped helping, and the window starts again from
// the newest pair (validation/README.md, "The Anderson history's Gram
// matrix, and restarts").
//
// The history is two blocks of m columns, dF and dE = dX + beta dF (all the
// update needs of dX), used as a ring: a new pair takes the column of the
// oldest once the history is full, so no step allocates, and the columns in
// use are at most two contiguous runs. A step reads dF twice, for the new
// dot products (dF^T W df_new and dF^T W f), and dE once, for the update
// (dE gamma).
//
// On several MPI ranks (the split of linalg/row_split.hpp) each rank keeps
// the history of its block of the unknowns only: the dot products are summed
// over the ranks (one reduction of 2m values: the Gram matrix's new column
// and the right-hand side), each rank updates its block of the next iterate,
// and the blocks are gathered, so every rank returns the same whole vector.
#pragma once

#include <deque>

#include <Eigen/Core>

#include "linalg/row_split.hpp"

namespace eisph {

class AndersonAcceleration {
 public:
  // depth m >= 1; beta in (0, 1]; weights: one per unknown (> 0), whole;
  // split: of the unknowns over the ranks (default: all of them here).
  AndersonAcceleration(int depth, double beta, Eigen::VectorXd weights, RowSplit split = {});

  // The next iterate from x_k and g(x_k).
  Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& g);
  // Forgets the history (the map g has changed, e.g. a new pseudo-time step).
  void restart();
  int history() const { return pairs_; }
  long stalled_windows() const { return stalled_windows_; }  // histories cleared because a full window stalled

 private:
  static constexpr double stagnation_ratio = 0.9;  // a full window must cut |f|_W by this factor, or restart

  void drop_oldest();
  void clear_history();
  Eigen::Index column(int age) const { return (oldest_ + age) % depth_; }  // age 0: the oldest pair

  int depth_;
  double beta_;
  RowSplit split_;
  Eigen::VectorXd weights_;       // this rank's block, as every vector below
  Eigen::MatrixXd df_, de_;       // the ring of columns dF and dE = dX + beta dF (allocated at the first pair)
  int oldest_ = 0, pairs_ = 0;    // the oldest pair's column and the pairs held
  Eigen::MatrixXd gram_;          // dF^T W dF, oldest first
  std::deque<double> residual_norms_;  // |f|_W of the last m iterates since the history was cleared, oldest first
  Eigen::VectorXd x_last_, f_last_;
  bool have_last_ = false;
  long stalled_windows_ = 0;
};

}  // namespace eisph
