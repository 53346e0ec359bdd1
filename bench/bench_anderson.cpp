// Speed of one Anderson update (solver/anderson_acceleration.hpp) with the
// history full: the new column of the Gram matrix and the right-hand side,
// the small solve and the update x_{k+1} = x_k + beta f_k - dE gamma. The
// unknowns n = 1.5e6 are one rank's share of the N = 1000 cavity on 2 ranks
// (3 unknowns a particle), the depth the steady mode's 40. Counter: GB/s of the
// history columns streamed (2 depth n doubles: dF once for the dot products,
// dE once for the update), a lower bound on the memory traffic.
//   build/eisph_bench --benchmark_filter=Anderson
#include <benchmark/benchmark.h>

#include <vector>

#include <Eigen/Core>

#include "solver/anderson_acceleration.hpp"

namespace {

void anderson_update(benchmark::State& state) {
  const auto n = static_cast<Eigen::Index>(state.range(0));
  const int depth = static_cast<int>(state.range(1));
  eisph::AndersonAcceleration anderson(depth, 1.0, Eigen::VectorXd::Ones(n));
  // g(x) = x + f_k with f_k = s^k r_k, r_k one of 2 depth random vectors: the
  // differences stay independent, so the conditioning test keeps every pair,
  // and |f| falls by s^depth = 0.82 a window, so the window is not restarted.
  std::vector<Eigen::VectorXd> r(2 * static_cast<std::size_t>(depth));
  for (auto& v : r) v = Eigen::VectorXd::Random(n);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  double scale = 1.0;
  std::size_t k = 0;
  const auto map = [&](const Eigen::VectorXd& y) {
    scale *= 0.995;
    return Eigen::VectorXd(y + scale * r[k++ % r.size()]);
  };
  for (int i = 0; i <= depth; ++i) x = anderson.next(x, map(x));  // fill the history
  for (auto _ : state) {
    const Eigen::VectorXd g = map(x);
    x = anderson.next(x, g);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["pairs"] = anderson.history();
  state.counters["history_GB_per_s"] = benchmark::Counter(
      2.0 * depth * static_cast<double>(n) * sizeof(double) * static_cast<double>(state.iterations()) / 1e9,
      benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(anderson_update)->Name("Anderson/update")->Args({1'500'000, 40})->Args({300'000, 40})->Unit(benchmark::kMillisecond)->MinTime(2);
