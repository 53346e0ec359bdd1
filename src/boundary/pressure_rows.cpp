#include "boundary/pressure_rows.hpp"

#include <algorithm>
#include <vector>

namespace eisph {

namespace {

// Compressed row-major storage filled row by row.
struct RowBuilder {
  std::vector<int> outer{0}, inner;
  std::vector<double> values;

  SparseMatrix matrix(Eigen::Index rows, Eigen::Index cols) const { return compressed_matrix(rows, cols, outer, inner, values); }
};

}  // namespace

PressureRows fold_pressure_rows(const SparseView& laplacian, const BoundaryConditions& boundary,
                                const ParticleSet& particles, bool with_A_s) {
  const auto& unknowns = boundary.unknown_particles();
  const auto& unknown_of = boundary.unknown_of_particle();
  const SparseMatrix& P = boundary.pressure_prolongation();
  const std::size_t m = unknowns.size();
  RowBuilder A, A_s;
  const auto entries = static_cast<std::size_t>(std::max<Eigen::Index>(0, laplacian.nonZeros()));
  A.inner.reserve(entries);
  A.values.reserve(entries);
  A.outer.reserve(m + 1);
  // The row being summed: a dense accumulator over the unknowns and the
  // columns it touches (a column's first touch marks it).
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m));
  std::vector<char> touched(m, 0);
  std::vector<int> columns;
  for (std::size_t k = 0; k < m; ++k) {
    const auto a = static_cast<Eigen::Index>(unknowns[k]);
    columns.clear();
    bool sorted = true;  // L's columns come sorted, and the unknowns are numbered in particle order
    for (SparseView::InnerIterator it(laplacian, a); it; ++it) {
      const int own = unknown_of[static_cast<std::size_t>(it.col())];
      if (own >= 0) {
        if (with_A_s) {
          A_s.inner.push_back(own);
          A_s.values.push_back(it.value());
        }
        const auto c = static_cast<std::size_t>(own);
        if (!touched[c]) {
          touched[c] = 1;
          sorted = sorted && (columns.empty() || columns.back() < own);
          columns.push_back(own);
        }
        sum[static_cast<Eigen::Index>(c)] += it.value();
        continue;
      }
      for (SparseMatrix::InnerIterator p(P, it.col()); p; ++p) {  // a dummy (or an outlet: no unknown, P's row empty)
        const auto c = static_cast<std::size_t>(p.col());
        if (!touched[c]) {
          touched[c] = 1;
          sorted = sorted && (columns.empty() || columns.back() < static_cast<int>(c));
          columns.push_back(static_cast<int>(c));
        }
        sum[static_cast<Eigen::Index>(c)] += it.value() * p.value();
      }
    }
    if (!sorted) std::sort(columns.begin(), columns.end());
    for (const int c : columns) {
      if (sum[c] != 0.0) {
        A.inner.push_back(c);
        A.values.push_back(sum[c]);
      }
      sum[c] = 0.0;
      touched[static_cast<std::size_t>(c)] = 0;
    }
    A.outer.push_back(static_cast<int>(A.inner.size()));
    if (with_A_s) A_s.outer.push_back(static_cast<int>(A_s.inner.size()));
  }
  PressureRows rows;
  const auto size = static_cast<Eigen::Index>(m);
  rows.A = A.matrix(size, size);
  if (with_A_s) {
    rows.A_s = A_s.matrix(size, size);
    rows.A_s.prune(0.0);
  }
  if (boundary.has_outlet()) return rows;  // the outlet fixes the level: A is nonsingular
  rows.mean_weights = Eigen::VectorXd::Zero(size);
  for (std::size_t k = 0; k < m; ++k) {
    const auto a = static_cast<std::size_t>(unknowns[k]);
    if (particles.kind[a] == ParticleKind::fluid) rows.mean_weights[static_cast<Eigen::Index>(k)] = particles.volume[a];
  }
  rows.mean_weights /= rows.mean_weights.sum();
  return rows;
}

}  // namespace eisph
