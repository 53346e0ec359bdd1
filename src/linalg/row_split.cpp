#include "linalg/row_split.hpp"

#include <algorithm>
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

RowSplit RowSplit::balanced(const std::vector<double>& weights) {
  RowSplit split = whole(static_cast<Eigen::Index>(weights.size()));
  if (weights.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("RowSplit: row count out of range");
  double total = 0;
  for (const double w : weights) {
    if (!(w >= 0)) throw std::invalid_argument("RowSplit: weights must be >= 0");
    total += w;
  }
  const int ranks = process_count();
  if (ranks == 1) return split;
  std::vector<int> starts(static_cast<std::size_t>(ranks) + 1, static_cast<int>(weights.size()));
  starts[0] = 0;
  double before = 0;  // the weight of rows [0, i)
  int r = 1;
  for (std::size_t i = 0; i < weights.size() && r < ranks; ++i) {
    while (r < ranks && before >= total * r / ranks) starts[static_cast<std::size_t>(r++)] = static_cast<int>(i);
    before += weights[i];
  }
  split.counts_.resize(static_cast<std::size_t>(ranks));
  split.offsets_.resize(static_cast<std::size_t>(ranks));
  for (std::size_t k = 0; k < split.counts_.size(); ++k) {
    split.offsets_[k] = starts[k];
    split.counts_[k] = starts[k + 1] - starts[k];
  }
  const auto rank = static_cast<std::size_t>(process_rank());
  split.first_ = split.offsets_[rank];
  split.end_ = split.first_ + split.counts_[rank];
  return split;
}

RowSplit RowSplit::following(const RowSplit& parent, const std::vector<int>& parent_row) {
  RowSplit split = whole(static_cast<Eigen::Index>(parent_row.size()));
  if (parent_row.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::invalid_argument("RowSplit: row count out of range");
  for (std::size_t i = 0; i < parent_row.size(); ++i)
    if (parent_row[i] < 0 || parent_row[i] >= parent.rows() || (i > 0 && parent_row[i] <= parent_row[i - 1]))
      throw std::invalid_argument("RowSplit::following: the parent rows must be increasing and within the parent");
  if (!parent.distributed()) return split;
  // The rows before each parent block's start, the same on every rank.
  const auto rows_before = [&](int parent_first) {
    return static_cast<int>(std::lower_bound(parent_row.begin(), parent_row.end(), parent_first) - parent_row.begin());
  };
  const std::size_t ranks = parent.counts_.size();
  split.counts_.resize(ranks);
  split.offsets_.resize(ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    split.offsets_[r] = rows_before(parent.offsets_[r]);
    split.counts_[r] = rows_before(parent.offsets_[r] + parent.counts_[r]) - split.offsets_[r];
  }
  const auto rank = static_cast<std::size_t>(process_rank());
  split.first_ = split.offsets_[rank];
  split.end_ = split.first_ + split.counts_[rank];
  return split;
}

void RowSplit::gather(Eigen::VectorXd& x) const { gather(x.data(), x.size()); }
void RowSplit::gather(std::vector<double>& x) const { gather(x.data(), static_cast<Eigen::Index>(x.size())); }

void RowSplit::gather(double* x, Eigen::Index size) const {
  if (size != rows_) throw std::invalid_argument("RowSplit::gather: size mismatch");
  if (!distributed()) return;
  mpi_check(MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, x, counts_.data(), offsets_.data(), MPI_DOUBLE,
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
