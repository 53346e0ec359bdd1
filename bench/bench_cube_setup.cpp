// The set-up of a three-dimensional particle set (issue 13): the lid-driven
// cube's particles (geometry/box.hpp), the neighbour search and the
// operators built a block of rows at a time, on one core, at N = 32 and 64
// (68,921 and 389,017 particles with the 4 dummy layers). Counters: pairs
// a particle, and L's entries (D and G share its pattern).
//   build/eisph_bench --benchmark_filter=Cube
#include <benchmark/benchmark.h>

#include "geometry/box.hpp"
#include "neighbours/neighbour_pairs.hpp"
#include "operators/operator_set.hpp"

namespace {

using namespace eisph;

ParticleSet cube(int n) {
  CavityGeometry g;
  g.n = n;
  return make_lid_driven_cube(g);
}

void neighbour_search(benchmark::State& state) {
  const ParticleSet p = cube(static_cast<int>(state.range(0)));
  std::size_t pairs = 0;
  for (auto _ : state) pairs = find_neighbour_pairs(p, 1.2).size();
  state.counters["particles"] = static_cast<double>(p.size());
  state.counters["pairs_a_particle"] = static_cast<double>(pairs) / static_cast<double>(p.size());
}

void operators_in_blocks(benchmark::State& state) {
  ParticleSet p = cube(static_cast<int>(state.range(0)));
  long entries = 0;
  for (auto _ : state)
    entries = build_sph_operators_in_blocks(p, OperatorOptions{}, PressureGradient::difference).laplacian.nonZeros();
  state.counters["particles"] = static_cast<double>(p.size());
  state.counters["L_entries"] = static_cast<double>(entries);
}

}  // namespace

BENCHMARK(neighbour_search)->Name("Cube/neighbour_search")->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(operators_in_blocks)->Name("Cube/operators_in_blocks")->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);
