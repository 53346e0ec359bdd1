#include "linalg/row_split.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <petscsys.h>

#include "linalg/petsc_session.hpp"

namespace eisph {

namespace {

void mpi_check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

}  // namespace

RowSplit::RowSplit(Eigen::Index rows) : rows_(rows), end_(rows) {
  if (rows < 0 || rows > std::numeric_limits<int>::max()) throw std::invalid_argument("RowSplit: row count out of range");
  const int ranks = process_count();
  if (ranks == 1) return;
  const int rank = process_rank();
  const auto n = static_cast<int>(rows);
  counts_.resize(static_cast<std::size_t>(ranks));
  offsets_.resize(static_cast<std::size_t>(ranks));
  int offset = 0;
  for (int r = 0; r < ranks; ++r) {  // PetscSplitOwnership's rule
    const int count = n / ranks + (r < n % ranks ? 1 : 0);
    counts_[static_cast<std::size_t>(r)] = count;
    offsets_[static_cast<std::size_t>(r)] = offset;
    offset += count;
  }
  first_ = offsets_[static_cast<std::size_t>(rank)];
  end_ = first_ + counts_[static_cast<std::size_t>(rank)];
}

RowSplit RowSplit::whole(Eigen::Index rows) {
  RowSplit split;
  split.rows_ = rows;
  split.end_ = rows;
  return split;
}

void RowSplit::gather(Eigen::VectorXd& x) const {
  if (x.size() != rows_) throw std::invalid_argument("RowSplit::gather: size mismatch");
  if (!distributed()) return;
  mpi_check(MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, x.data(), counts_.data(), offsets_.data(), MPI_DOUBLE,
                           PETSC_COMM_WORLD),
            "MPI_Allgatherv");
}

double RowSplit::sum(double local) const {
  if (!distributed()) return local;
  double total = 0;
  mpi_check(MPI_Allreduce(&local, &total, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD), "MPI_Allreduce");
  return total;
}

double RowSplit::max(double local) const {
  if (!distributed()) return local;
  if (std::isnan(local)) local = std::numeric_limits<double>::infinity();  // a NaN must not vanish in MPI_MAX
  double largest = 0;
  mpi_check(MPI_Allreduce(&local, &largest, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD), "MPI_Allreduce");
  return largest;
}

void RowSplit::sum(Eigen::VectorXd& values) const {
  if (!distributed() || values.size() == 0) return;
  mpi_check(MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
                          PETSC_COMM_WORLD),
            "MPI_Allreduce");
}

}  // namespace eisph
