#include "operators/momentum_exchange.hpp"

namespace eisph {

ForceSum force_sum(const SparseView& op, const Eigen::VectorXd& f, const std::vector<char>& in_set,
                   const std::vector<double>& volume, double diagonal_sign) {
  ForceSum sum;
  for (Eigen::Index a = 0; a < op.outerSize(); ++a) {
    const auto ua = static_cast<std::size_t>(a);
    if (!in_set[ua]) continue;
    double row = 0, internal = 0;
    for (SparseView::InnerIterator it(op, a); it; ++it) {
      row += it.value() * f[it.col()];
      const auto b = static_cast<std::size_t>(it.col());
      if (it.col() != a && in_set[b]) internal += it.value() * (f[it.col()] + diagonal_sign * f[a]);
    }
    sum.net += volume[ua] * row;
    sum.internal += volume[ua] * internal;
  }
  return sum;
}

}  // namespace eisph
