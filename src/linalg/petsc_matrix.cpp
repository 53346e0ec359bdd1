#include "linalg/petsc_matrix.hpp"

#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "linalg/petsc_error.hpp"
#include "linalg/petsc_session.hpp"

namespace eisph {

namespace {

using PetscRows = Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>;  // CSR with PETSc's index type

// A compressed CSR of A with PETSc's index type: A itself when it is one
// already (no copy), else `copy`.
template <class Matrix>
const PetscRows& petsc_rows(const Matrix& A, PetscRows& copy) {
  if constexpr (std::is_same_v<Matrix, PetscRows>)
    if (A.isCompressed()) return A;
  copy = A;
  return copy;
}

}  // namespace

PetscMatrix::PetscMatrix(const Eigen::SparseMatrix<double>& A, const RowSplit& layout) {
  PetscRows copy;
  make(petsc_rows(A, copy), layout);
}

PetscMatrix::PetscMatrix(const Eigen::SparseMatrix<double, Eigen::RowMajor>& A, const RowSplit& layout) {
  PetscRows copy;
  make(petsc_rows(A, copy), layout);
}

void PetscMatrix::make(const Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>& rows, const RowSplit& layout) {
  petsc_require();
  if (rows.rows() != rows.cols()) throw std::invalid_argument("PetscMatrix: the matrix must be square");
  if (layout.rows() != 0 && layout.rows() != rows.rows()) throw std::invalid_argument("PetscMatrix: the layout's size");
  rows_ = static_cast<PetscInt>(rows.rows());
  try {
    fill(rows, layout);
  } catch (...) {
    if (mat_ != nullptr) MatDestroy(&mat_);  // the destructor does not run after a constructor throws
    throw;
  }
}

PetscMatrix::PetscMatrix(Eigen::SparseMatrix<double, Eigen::RowMajor> A, CompressedRows) {
  petsc_require();
  if (A.rows() != A.cols()) throw std::invalid_argument("PetscMatrix: the matrix must be square");
  A.makeCompressed();
  rows_ = static_cast<PetscInt>(A.rows());
  try {
    if constexpr (std::is_same_v<PetscInt, int>) {
      if (process_count() == 1) {
        arrays_ = std::move(A);
        petsc_check(MatCreateSeqAIJWithArrays(PETSC_COMM_WORLD, rows_, rows_, arrays_.outerIndexPtr(),
                                              arrays_.innerIndexPtr(), arrays_.valuePtr(), &mat_),
                    "MatCreateSeqAIJWithArrays");
        petsc_check(MatSetOption(mat_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
        return;
      }
      copy_rows(A);
    } else {
      copy_rows(Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>(A));
    }
  } catch (...) {
    if (mat_ != nullptr) MatDestroy(&mat_);  // the destructor does not run after a constructor throws
    throw;
  }
}

PetscMatrix::PetscMatrix(const PetscMatrix& A, PinnedTranspose pinned) : rows_(A.rows_) {
  if (pinned.row < 0 || pinned.row >= rows_) throw std::invalid_argument("PetscMatrix: the pinned row is out of range");
  try {
    petsc_check(MatTranspose(A.mat_, MAT_INITIAL_MATRIX, &mat_), "MatTranspose");
    PetscInt first = 0, end = 0;
    petsc_check(MatGetOwnershipRange(mat_, &first, &end), "MatGetOwnershipRange");
    const bool mine = pinned.row >= first && pinned.row < end;  // the owner zeroes it
    petsc_check(MatZeroRows(mat_, mine ? 1 : 0, &pinned.row, 1.0, nullptr, nullptr), "MatZeroRows");
  } catch (...) {
    if (mat_ != nullptr) MatDestroy(&mat_);
    throw;
  }
}

// Several ranks: each its own rows, copied in one call.
void PetscMatrix::copy_rows(const Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>& rows) {
  petsc_check(MatCreate(PETSC_COMM_WORLD, &mat_), "MatCreate");
  petsc_check(MatSetSizes(mat_, PETSC_DECIDE, PETSC_DECIDE, rows_, rows_), "MatSetSizes");
  petsc_check(MatSetType(mat_, MATAIJ), "MatSetType");
  PetscLayout row_layout = nullptr, column_layout = nullptr;
  petsc_check(MatGetLayouts(mat_, &row_layout, &column_layout), "MatGetLayouts");
  petsc_check(PetscLayoutSetUp(row_layout), "PetscLayoutSetUp");
  PetscInt first = 0, end = 0;
  petsc_check(PetscLayoutGetRange(row_layout, &first, &end), "PetscLayoutGetRange");
  const PetscInt* outer = rows.outerIndexPtr();
  // Each call is a no-op for the other type; the MPI one wants the rank's
  // rows with their offsets from the first.
  std::vector<PetscInt> local(static_cast<std::size_t>(end - first) + 1);
  for (PetscInt r = first; r <= end; ++r) local[static_cast<std::size_t>(r - first)] = outer[r] - outer[first];
  petsc_check(MatSeqAIJSetPreallocationCSR(mat_, outer, rows.innerIndexPtr(), rows.valuePtr()),
              "MatSeqAIJSetPreallocationCSR");
  petsc_check(MatMPIAIJSetPreallocationCSR(mat_, local.data(), rows.innerIndexPtr() + outer[first],
                                           rows.valuePtr() + outer[first]),
              "MatMPIAIJSetPreallocationCSR");
  petsc_check(MatSetOption(mat_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
}

void PetscMatrix::fill(const Eigen::SparseMatrix<double, Eigen::RowMajor, PetscInt>& rows, const RowSplit& layout) {
  petsc_check(MatCreate(PETSC_COMM_WORLD, &mat_), "MatCreate");
  const PetscInt local = layout.rows() != 0 && process_count() > 1 ? static_cast<PetscInt>(layout.size()) : PETSC_DECIDE;
  petsc_check(MatSetSizes(mat_, local, local, rows_, rows_), "MatSetSizes");
  petsc_check(MatSetType(mat_, MATAIJ), "MatSetType");
  PetscLayout row_layout = nullptr, column_layout = nullptr;  // the owned rows, before preallocation
  petsc_check(MatGetLayouts(mat_, &row_layout, &column_layout), "MatGetLayouts");
  petsc_check(PetscLayoutSetUp(row_layout), "PetscLayoutSetUp");
  PetscInt first = 0, end = 0;
  petsc_check(PetscLayoutGetRange(row_layout, &first, &end), "PetscLayoutGetRange");
  std::vector<PetscInt> diagonal(static_cast<std::size_t>(end - first)), off(diagonal.size());
  for (PetscInt r = first; r < end; ++r)
    for (std::remove_cvref_t<decltype(rows)>::InnerIterator it(rows, r); it; ++it) {
      const auto c = static_cast<PetscInt>(it.col());
      ++(c >= first && c < end ? diagonal : off)[static_cast<std::size_t>(r - first)];
    }
  std::vector<PetscInt> total(diagonal.size());
  for (std::size_t k = 0; k < total.size(); ++k) {
    total[k] = diagonal[k] + off[k];
    diagonal_entries_ += diagonal[k];
    off_diagonal_entries_ += off[k];
  }
  first_row_ = first;
  end_row_ = end;
  distributed_ = process_count() > 1;
  // Each call is a no-op for the other type.
  petsc_check(MatSeqAIJSetPreallocation(mat_, 0, total.data()), "MatSeqAIJSetPreallocation");
  petsc_check(MatMPIAIJSetPreallocation(mat_, 0, diagonal.data(), 0, off.data()), "MatMPIAIJSetPreallocation");
  petsc_check(MatSetOption(mat_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
  const PetscInt* outer = rows.outerIndexPtr();
  for (PetscInt r = first; r < end; ++r) {
    const PetscInt count = outer[r + 1] - outer[r];
    petsc_check(MatSetValues(mat_, 1, &r, count, rows.innerIndexPtr() + outer[r], rows.valuePtr() + outer[r],
                             INSERT_VALUES),
                "MatSetValues");
  }
  petsc_check(MatAssemblyBegin(mat_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(mat_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  // A Refill writes into PETSc's storage entry by entry: it must hold
  // exactly these entries (explicit zeros are kept; nothing was dropped).
  const auto stored = [](Mat block) {
    MatInfo info;
    petsc_check(MatGetInfo(block, MAT_LOCAL, &info), "MatGetInfo");
    return static_cast<PetscInt>(info.nz_used);
  };
  const auto [diagonal_block, off_diagonal_block] = blocks();
  if (stored(diagonal_block) != diagonal_entries_ ||
      (off_diagonal_block != nullptr && stored(off_diagonal_block) != off_diagonal_entries_))
    throw std::logic_error("PetscMatrix: PETSc does not store the matrix's pattern as given");
  refillable_ = true;
}

// The SeqAIJ storage of the rank's rows: the matrix itself on one rank; on
// several the MPIAIJ's diagonal block and off-diagonal block.
std::pair<Mat, Mat> PetscMatrix::blocks() const {
  if (!distributed_) return {mat_, nullptr};
  Mat diagonal = nullptr, off_diagonal = nullptr;
  petsc_check(MatMPIAIJGetSeqAIJ(mat_, &diagonal, &off_diagonal, nullptr), "MatMPIAIJGetSeqAIJ");
  return {diagonal, off_diagonal};
}

// The values go straight into PETSc's storage of the rank's rows: on one
// rank the SeqAIJ's value array, on several the MPIAIJ's diagonal block (the
// rank's own columns) and off-diagonal block (the others, in increasing
// global order, as garray keeps them). Both hold each row sorted by column,
// as the Eigen row does, so each value's place is its turn in the row: a copy
// without a search and without an index map (MatSetValuesCOO would keep two
// PetscCount arrays of the entries' length). The assembly that follows
// marks the Mat changed, so that a solver rebuilds its preconditioner.
PetscMatrix::Refill::Refill(PetscMatrix& matrix) : matrix_(matrix), first_(matrix.first_row_), end_(matrix.end_row_) {
  if (!matrix.refillable_) throw std::logic_error("PetscMatrix::Refill: a matrix made from compressed rows is not refilled");
  std::tie(diagonal_, off_diagonal_) = matrix.blocks();
  petsc_check(MatSeqAIJGetArray(diagonal_, &d_), "MatSeqAIJGetArray");
  if (off_diagonal_ != nullptr) {
    try {
      petsc_check(MatSeqAIJGetArray(off_diagonal_, &o_), "MatSeqAIJGetArray");
    } catch (...) {
      MatSeqAIJRestoreArray(diagonal_, &d_);
      throw;
    }
  }
  d_start_ = d_;
  o_start_ = o_;
}

PetscMatrix::Refill::~Refill() { give_back(); }

void PetscMatrix::Refill::give_back() {
  if (d_start_ != nullptr) MatSeqAIJRestoreArray(diagonal_, &d_start_);
  if (o_start_ != nullptr) MatSeqAIJRestoreArray(off_diagonal_, &o_start_);
  d_start_ = o_start_ = nullptr;
}

void PetscMatrix::Refill::finish() {
  const bool complete = d_ - d_start_ == matrix_.diagonal_entries_ && o_ - o_start_ == matrix_.off_diagonal_entries_;
  give_back();
  if (!complete) throw std::logic_error("PetscMatrix::Refill: the values put are not the rank's entries of the pattern");
  // No value is stashed for another rank, so this only marks the Mat changed.
  petsc_check(MatAssemblyBegin(matrix_.mat_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(matrix_.mat_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

PetscMatrix::~PetscMatrix() {
  if (mat_ != nullptr) MatDestroy(&mat_);
}

PetscVector::PetscVector(const PetscMatrix& layout) {
  petsc_check(MatCreateVecs(layout.get(), &vec_, nullptr), "MatCreateVecs");
}

PetscVector::~PetscVector() {
  if (to_all_ != nullptr) VecScatterDestroy(&to_all_);
  if (whole_ != nullptr) VecDestroy(&whole_);
  if (vec_ != nullptr) VecDestroy(&vec_);
}

void PetscVector::assign(const Eigen::VectorXd& x) {
  PetscInt first = 0, end = 0, size = 0;
  petsc_check(VecGetOwnershipRange(vec_, &first, &end), "VecGetOwnershipRange");
  petsc_check(VecGetSize(vec_, &size), "VecGetSize");
  if (x.size() != size) throw std::invalid_argument("PetscVector: size mismatch");
  PetscScalar* a = nullptr;
  petsc_check(VecGetArray(vec_, &a), "VecGetArray");
  for (PetscInt i = first; i < end; ++i) a[i - first] = x[i];
  petsc_check(VecRestoreArray(vec_, &a), "VecRestoreArray");
}

void PetscVector::copy_rows_to(Eigen::VectorXd& x) const {
  PetscInt first = 0, end = 0, size = 0;
  petsc_check(VecGetOwnershipRange(vec_, &first, &end), "VecGetOwnershipRange");
  petsc_check(VecGetSize(vec_, &size), "VecGetSize");
  if (x.size() != size) throw std::invalid_argument("PetscVector: size mismatch");
  const PetscScalar* a = nullptr;
  petsc_check(VecGetArrayRead(vec_, &a), "VecGetArrayRead");
  for (PetscInt i = first; i < end; ++i) x[i] = a[i - first];
  petsc_check(VecRestoreArrayRead(vec_, &a), "VecRestoreArrayRead");
}

void PetscVector::copy_to(Eigen::VectorXd& x) {
  PetscInt first = 0, end = 0, size = 0;
  petsc_check(VecGetOwnershipRange(vec_, &first, &end), "VecGetOwnershipRange");
  petsc_check(VecGetSize(vec_, &size), "VecGetSize");
  if (x.size() != size) x.resize(size);
  if (end - first == size) {  // one rank: its rows are every row
    copy_rows_to(x);
    return;
  }
  // Several ranks: gather the whole vector here.
  if (to_all_ == nullptr) petsc_check(VecScatterCreateToAll(vec_, &to_all_, &whole_), "VecScatterCreateToAll");
  petsc_check(VecScatterBegin(to_all_, vec_, whole_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  petsc_check(VecScatterEnd(to_all_, vec_, whole_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  const PetscScalar* a = nullptr;
  petsc_check(VecGetArrayRead(whole_, &a), "VecGetArrayRead");
  for (PetscInt i = 0; i < size; ++i) x[i] = a[i];
  petsc_check(VecRestoreArrayRead(whole_, &a), "VecRestoreArrayRead");
}

void PetscProduct::rows(const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  in_.assign(x);
  petsc_check(MatMult(A_.get(), in_.get(), out_.get()), "MatMult");
  out_.copy_rows_to(y);
}

}  // namespace eisph
