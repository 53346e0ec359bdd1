// The row split of the replicated-data stage (linalg/row_split.hpp) and the
// Anderson acceleration kept by blocks of rows (solver/anderson_acceleration.hpp).
// Run serially in the suite and on 2 and 3 MPI ranks by CTest's
// MpiRanks<N>.PetscSolvers, where each rank checks the distributed result
// against the serial one it computes itself.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <petscvec.h>

#include "linalg/petsc_session.hpp"
#include "linalg/row_split.hpp"
#include "solver/anderson_acceleration.hpp"

namespace eisph {
namespace {

// The blocks are PETSc's own layout of a vector of the same size, so a
// rank's rows of a product are its rows of a distributed solve.
TEST(RowSplit, BlocksAreTheRowsPetscGivesThisRank) {
  petsc_require();
  for (const PetscInt n : {0, 1, 2, 7, 1000, 14161}) {
    Vec x = nullptr;
    ASSERT_EQ(VecCreateMPI(PETSC_COMM_WORLD, PETSC_DECIDE, n, &x), 0);
    PetscInt first = 0, end = 0;
    ASSERT_EQ(VecGetOwnershipRange(x, &first, &end), 0);
    VecDestroy(&x);
    const RowSplit split(n);
    EXPECT_EQ(split.rows(), n);
    EXPECT_EQ(split.first(), first) << "n = " << n;
    EXPECT_EQ(split.end(), end) << "n = " << n;
    EXPECT_EQ(split.distributed(), process_count() > 1);
  }
  const RowSplit whole = RowSplit::whole(10);
  EXPECT_EQ(whole.first(), 0);
  EXPECT_EQ(whole.end(), 10);
  EXPECT_FALSE(whole.distributed());
}

// Blocks by weight: contiguous, covering every row, each rank's weight within
// one row's weight of an equal share (the particles of a lattice case: fluid
// rows of 25 entries first, then the dummies' empty rows).
TEST(RowSplit, BalancedBlocksCarryEqualWeights) {
  petsc_require();
  std::vector<double> weights(14161, 1.0);
  for (std::size_t a = 0; a < 12321; ++a) weights[a] = 26.0;
  const RowSplit split = RowSplit::balanced(weights);
  const int ranks = process_count(), rank = process_rank();
  EXPECT_EQ(split.rows(), 14161);
  double mine = 0;
  for (Eigen::Index a = split.first(); a < split.end(); ++a) mine += weights[static_cast<std::size_t>(a)];
  double total = 0;
  for (const double w : weights) total += w;
  EXPECT_NEAR(mine, total / ranks, 26.0) << "rank " << rank;
  EXPECT_EQ(split.sum(static_cast<double>(split.size())), 14161.0);  // the blocks cover every row once
  EXPECT_EQ(split.max(static_cast<double>(split.end())), 14161.0);
  // Contiguous: gathering each rank's block of the row numbers gives 0, 1, 2, ...
  Eigen::VectorXd x = Eigen::VectorXd::Constant(14161, -1.0);
  for (Eigen::Index a = split.first(); a < split.end(); ++a) x[a] = static_cast<double>(a);
  split.gather(x);
  for (Eigen::Index a = 0; a < x.size(); ++a) ASSERT_EQ(x[a], static_cast<double>(a));
  EXPECT_THROW(RowSplit::balanced({1.0, -1.0}), std::invalid_argument);
}

// A split that follows another: rows i go with parent rows parent_row[i]
// (every third particle a pressure unknown, say), so each rank owns exactly
// the rows whose parent row is in its parent block, and the blocks are
// contiguous and cover every row once.
TEST(RowSplit, FollowingBlocksBelongToTheParentBlocks) {
  petsc_require();
  std::vector<double> weights(3000, 1.0);
  for (std::size_t a = 0; a < 2000; ++a) weights[a] = 26.0;
  const RowSplit parent = RowSplit::balanced(weights);
  std::vector<int> parent_row;
  for (int a = 1; a < 3000; a += 3) parent_row.push_back(a);
  const RowSplit split = RowSplit::following(parent, parent_row);
  EXPECT_EQ(split.rows(), static_cast<Eigen::Index>(parent_row.size()));
  EXPECT_EQ(split.distributed(), parent.distributed());
  for (Eigen::Index i = 0; i < split.rows(); ++i) {
    const int a = parent_row[static_cast<std::size_t>(i)];
    const bool mine = i >= split.first() && i < split.end();
    ASSERT_EQ(mine, a >= parent.first() && a < parent.end()) << "row " << i << ", parent row " << a;
  }
  EXPECT_EQ(split.sum(static_cast<double>(split.size())), static_cast<double>(parent_row.size()));
  Eigen::VectorXd x = Eigen::VectorXd::Constant(split.rows(), -1.0);
  for (Eigen::Index i = split.first(); i < split.end(); ++i) x[i] = static_cast<double>(i);
  split.gather(x);
  for (Eigen::Index i = 0; i < x.size(); ++i) ASSERT_EQ(x[i], static_cast<double>(i));
  EXPECT_THROW(RowSplit::following(parent, {5, 4}), std::invalid_argument);     // not increasing
  EXPECT_THROW(RowSplit::following(parent, {0, 3000}), std::invalid_argument);  // outside the parent
}

TEST(RowSplit, GatherSumAndMaxGiveEveryRankTheWholeResult) {
  petsc_require();
  const Eigen::Index n = 1001;
  const RowSplit split(n);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index i = split.first(); i < split.end(); ++i) x[i] = std::sin(0.1 * static_cast<double>(i));
  split.gather(x);
  for (Eigen::Index i = 0; i < n; ++i) ASSERT_EQ(x[i], std::sin(0.1 * static_cast<double>(i))) << "row " << i;

  const int ranks = process_count(), rank = process_rank();
  EXPECT_EQ(split.sum(rank + 1.0), ranks * (ranks + 1) / 2.0);
  EXPECT_EQ(split.max(static_cast<double>(rank)), ranks - 1.0);
  Eigen::VectorXd values(3);
  values << 1.0, rank, -2.0 * rank;
  split.sum(values);
  EXPECT_EQ(values[0], ranks);
  EXPECT_EQ(values[1], ranks * (ranks - 1) / 2.0);
  EXPECT_EQ(values[2], -1.0 * ranks * (ranks - 1));
  // A NaN on one rank (a blow-up there) is not lost in the maximum.
  const double with_nan = split.max(rank == 0 ? std::numeric_limits<double>::quiet_NaN() : 1.0);
  EXPECT_FALSE(std::isfinite(with_nan));
}

// A linear fixed point x = M x + c, M diagonal with 10 distinct values up to
// 0.99 (so Anderson, like GMRES, converges in about 10 iterations): kept by
// blocks it gives the serial iterates, up to the order of the dot products'
// sums: measured on 3 ranks, 5e-17 of |x| at the first iteration, growing to
// 1.5e-12 at the tenth as the differences become nearly dependent (the Gram
// matrix's condition grows as the iteration converges), back to 2e-15 once
// converged; bound 1e-11.
TEST(RowSplit, AndersonByBlocksGivesTheSerialIterates) {
  petsc_require();
  const Eigen::Index n = 500;
  Eigen::VectorXd m(n), c(n), weights(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n);
    m[i] = 0.11 * static_cast<double>(i % 10);
    c[i] = std::sin(7.0 * s);
    weights[i] = i < n / 2 ? 1.0 : 4.0;
  }
  AndersonAcceleration serial(20, 1.0, weights, RowSplit::whole(n));
  AndersonAcceleration blocks(20, 1.0, weights, RowSplit(n));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n), y = x;
  for (int k = 0; k < 30; ++k) {
    x = serial.next(x, m.cwiseProduct(x) + c);
    y = blocks.next(y, m.cwiseProduct(y) + c);
    ASSERT_LE((x - y).norm(), 1e-11 * x.norm()) << "iteration " << k;
  }
  const Eigen::VectorXd exact = c.array() / (1.0 - m.array());
  EXPECT_LE((y - exact).norm(), 1e-8 * exact.norm());
}

}  // namespace
}  // namespace eisph
