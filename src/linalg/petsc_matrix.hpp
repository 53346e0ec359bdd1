// PETSc matrices and vectors made from Eigen's, owned (RAII).
//
// PetscMatrix: an AIJ matrix (MATAIJ: SeqAIJ on one rank, MPIAIJ on several)
// of a square Eigen sparse matrix, its rows split over the ranks by a given
// RowSplit (linalg/row_split.hpp) or by PETSc's default, and its columns the
// same way; preallocated exactly from its row lengths
// (split into the diagonal and off-diagonal blocks of the rank's rows, as
// MPIAIJ wants) and filled with one MatSetValues per row; a Refill writes
// new values into it in the same pattern, written straight into PETSc's
// storage (the .cpp says how). Each rank inserts
// the rows it owns (MatGetOwnershipRange) and reads no other row of the Eigen
// matrix, which may hold the rank's rows alone (the others empty) or be
// replicated; on one rank it owns every row.
//
// PetscVector: a vector with the matrix's row layout (MatCreateVecs), filled
// from an Eigen vector over the rank's rows and copied back whole: on several
// ranks copy_to gathers every rank's rows into every rank's Eigen vector
// (VecScatterCreateToAll, made at the first copy and kept), so that the
// callers, which hold whole fields, see the same solution on every rank.
#pragma once

#include <utility>

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <petscmat.h>

#include "linalg/row_split.hpp"

namespace eisph {

class PetscMatrix {
 public:
  // layout: the rows each rank owns (a split of A.rows(); default PETSc's).
  explicit PetscMatrix(const Eigen::SparseMatrix<double>& A, const RowSplit& layout = {});
  explicit PetscMatrix(const Eigen::SparseMatrix<double, Eigen::RowMajor>& A, const RowSplit& layout = {});
  // From compressed rows (a compressed row-major A, columns sorted in each
  // row), for a matrix made anew every step (lisph's pressure matrix): on one
  // rank the Mat uses A's arrays, which it keeps (MatCreateSeqAIJWithArrays,
  // no copy); on several, each rank's rows are copied in one call
  // (MatMPIAIJSetPreallocationCSR).
  struct CompressedRows {};
  PetscMatrix(Eigen::SparseMatrix<double, Eigen::RowMajor> A, CompressedRows);
  // A^T with row `row` replaced by e_row, distributed as A is (MatTranspose,
  // then MatZeroRows): the system of a singular A's left null vector. Not
  // refilled.
  struct PinnedTranspose {
    PetscInt row;
  };
  PetscMatrix(const PetscMatrix& A, PinnedTranspose pinned);
  ~PetscMatrix();
  PetscMatrix(const PetscMatrix&) = delete;
  PetscMatrix& operator=(const PetscMatrix&) = delete;

  // New values in the same pattern (the implicit momentum's matrix, each
  // step), written straight into PETSc's storage of the rank's rows, so that
  // the caller keeps no copy of them: put() each value of the rank's rows in
  // row order, with its column (every entry of the pattern the matrix was
  // made with, in that order), then finish(). A solver of this matrix
  // rebuilds its preconditioner at its next solve (the Mat's state changed).
  // For a matrix of the first constructor only.
  class Refill {
   public:
    explicit Refill(PetscMatrix& matrix);
    ~Refill();  // without finish(): the arrays given back, the values as far as written
    Refill(const Refill&) = delete;
    Refill& operator=(const Refill&) = delete;
    void put(PetscInt column, double value) { *(column >= first_ && column < end_ ? d_++ : o_++) = value; }
    void finish();  // every entry put (std::logic_error if not), then the assembly

   private:
    void give_back();
    PetscMatrix& matrix_;
    Mat diagonal_ = nullptr, off_diagonal_ = nullptr;
    PetscScalar *d_ = nullptr, *o_ = nullptr, *d_start_ = nullptr, *o_start_ = nullptr;
    PetscInt first_ = 0, end_ = 0;
  };

  Mat get() const { return mat_; }
  PetscInt rows() const { return rows_; }

 private:
  void make(const Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>& rows, const RowSplit& layout);
  void fill(const Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>& rows, const RowSplit& layout);
  void copy_rows(const Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>& rows);
  std::pair<Mat, Mat> blocks() const;  // the rank's diagonal and off-diagonal SeqAIJ blocks (one rank: the Mat, none)

  Mat mat_ = nullptr;
  PetscInt rows_ = 0;
  // Refill's bookkeeping (the first constructor): the rank's rows, their
  // entries in the rank's columns and in the others, MPIAIJ or SeqAIJ.
  PetscInt first_row_ = 0, end_row_ = 0;
  PetscInt diagonal_entries_ = 0, off_diagonal_entries_ = 0;
  bool distributed_ = false;
  bool refillable_ = false;
  Eigen::SparseMatrix<double, Eigen::RowMajor> arrays_;  // CompressedRows on one rank: the Mat's storage
};

class PetscVector {
 public:
  explicit PetscVector(const PetscMatrix& layout);  // zero, the matrix's row layout
  ~PetscVector();
  PetscVector(const PetscVector&) = delete;
  PetscVector& operator=(const PetscVector&) = delete;

  void assign(const Eigen::VectorXd& x);   // the rank's rows of x
  void copy_to(Eigen::VectorXd& x);        // every row, on every rank (x resized to the global size)
  // The rank's rows into x's same rows (x of the global size; the others untouched).
  void copy_rows_to(Eigen::VectorXd& x) const;
  Vec get() const { return vec_; }

 private:
  Vec vec_ = nullptr;
  VecScatter to_all_ = nullptr;  // several ranks: the gather into whole_
  Vec whole_ = nullptr;          // a sequential copy of the whole vector on this rank
};

// y = A x on this rank's rows, through PETSc's MatMult (x whole on every
// rank, as the callers hold it; y's other rows untouched), with the two
// vectors of A's layout kept for the next product.
class PetscProduct {
 public:
  explicit PetscProduct(const PetscMatrix& A) : A_(A), in_(A), out_(A) {}
  void rows(const Eigen::VectorXd& x, Eigen::VectorXd& y);

 private:
  const PetscMatrix& A_;
  PetscVector in_, out_;
};

}  // namespace eisph
