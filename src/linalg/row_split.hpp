// A split of n rows over the run's MPI ranks into contiguous blocks, by
// default in PETSc's layout
// (PETSC_DECIDE: n / size rows on each rank, one more on the first n % size),
// so that a rank's block of a vector is the block of rows it owns in the
// distributed matrices of the same size (linalg/petsc_matrix.hpp).
//
// balanced() splits by weight instead, for work no PETSc object shares.
//
// The distributed-operator stage (app/parallel_run.hpp) shares out the work
// of a step with it: every rank holds every field whole and its own rows of
// the operators, computes its own block of a product, a residual or an
// update, and gather() makes the result whole on every rank again
// (MPI_Allgatherv), while sum() and max() reduce what each rank found over
// its block (MPI_Allreduce). On one rank, or while PETSc is
// not started, the rank owns every row and these are identities.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace eisph {

class RowSplit {
 public:
  RowSplit() = default;
  // n rows over the ranks of PETSC_COMM_WORLD (all of them here on one rank).
  explicit RowSplit(Eigen::Index rows);
  // Every row on this rank: the split of a serial computation.
  static RowSplit whole(Eigen::Index rows);
  // Contiguous blocks of about equal total weight (a row's cost: its entries
  // in the operators), for work that no PETSc object of the same size shares:
  // rank r's block starts at the first row whose preceding weights reach
  // r / size of the total.
  static RowSplit balanced(const std::vector<double>& weights);
  // The blocks of rows that follow another split's: row i goes with the
  // parent row parent_row[i] (increasing), so rank r owns the rows whose
  // parent rows are in its parent block. The pressure unknowns and the
  // momentum particles follow the particles this way, so that a rank's rows
  // of every matrix and vector belong to its own particles.
  static RowSplit following(const RowSplit& parent, const std::vector<int>& parent_row);

  Eigen::Index rows() const { return rows_; }    // global
  Eigen::Index first() const { return first_; }  // this rank's block [first, end)
  Eigen::Index end() const { return end_; }
  Eigen::Index size() const { return end_ - first_; }
  bool owns(Eigen::Index row) const { return row >= first_ && row < end_; }  // in this rank's block
  bool distributed() const { return counts_.size() > 1; }

  // x (size rows()): every rank's block of x into every rank's x.
  void gather(Eigen::VectorXd& x) const;
  void gather(std::vector<double>& x) const;
  // The sum / the maximum over the ranks of each rank's value (a NaN counts
  // as +infinity in the maximum, so that a blow-up on one rank is seen by all).
  double sum(double local) const;
  double max(double local) const;
  // Element by element: each rank's values replaced by their sum over the ranks.
  void sum(Eigen::VectorXd& values) const;

 private:
  Eigen::Index rows_ = 0, first_ = 0, end_ = 0;
  void gather(double* x, Eigen::Index size) const;
  std::vector<int> counts_, offsets_;  // each rank's block (several ranks only)
};

}  // namespace eisph
