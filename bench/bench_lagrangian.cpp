// Speed of one step of the Lagrangian comparison methods on the Re = 1000,
// 60 x 60 cavity, which rebuild their neighbours, operators and boundary maps
// (and, lisph, the pressure matrix and its factorisation) every step. Counters
// in ms: the rebuild (neighbours + operators + boundary maps), lisph's
// factorisation and solve, and the rest of the step.
//   build/eisph_bench --benchmark_filter=lagrangian
#include <benchmark/benchmark.h>

#include <string>

#include "app/case_flow_solver.hpp"
#include "case/case_reader.hpp"
#include "solver/flow_solver.hpp"

namespace {

using namespace eisph;

void lagrangian_step(benchmark::State& state, const std::string& method, const std::string& courant) {
  const CaseConfig config = read_case(std::string(EISPH_SOURCE_DIR) + "/cases/cavity/re1000_n60.toml",
                                      {"solver.method=" + method, "time.courant=" + courant, "cavity.lid_corners=lid"});
  const auto solver = make_case_flow_solver(config);
  for (int k = 0; k < 20; ++k) solver->step();  // leave the impulsive start (wcsph: well before it diverges, t ~ 0.17 s)
  const PhaseTimes before = solver->phase_times();
  for (auto _ : state) benchmark::DoNotOptimize(solver->step());
  const PhaseTimes& after = solver->phase_times();
  const double n = static_cast<double>(state.iterations());
  state.counters["rebuild_ms"] = 1e3 * (after.neighbours_operators - before.neighbours_operators) / n;
  state.counters["factorisation_ms"] = 1e3 * (after.factorisation - before.factorisation) / n;
  state.counters["solve_ms"] = 1e3 * (after.poisson_solve - before.poisson_solve) / n;
  state.counters["particles"] = static_cast<double>(solver->particles().size());
}

// Fixed iteration counts: wcsph 200 steps (to t ~ 0.08 s, before its blow-up at
// t ~ 0.17 s on this case), lisph 30 steps.
BENCHMARK_CAPTURE(lagrangian_step, lagrangian_wcsph_Re1000_N60, "wcsph", "0.5")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200);
BENCHMARK_CAPTURE(lagrangian_step, lagrangian_lisph_Re1000_N60, "lisph", "1")->Unit(benchmark::kMillisecond)->Iterations(30);

}  // namespace
