// Speed of the EISPH step on the cavity. For each case: seconds per step and
// its split into predictor, Poisson right-hand side, Poisson solve and
// projection (counters in ms), particle-steps per second, and the set-up
// (neighbours, operators, pressure factorisation).
//   build/eisph_bench [--benchmark_filter=Re1000_N110]
#include <benchmark/benchmark.h>

#include <string>

#include "case/case_reader.hpp"
#include "solver/eisph_solver.hpp"

namespace {

using namespace eisph;

// A shipped cavity case with the given pressure solver and projection scheme.
CaseConfig load(const std::string& name, const std::string& solver, const std::string& projection = "stabilised") {
  return read_case(std::string(EISPH_SOURCE_DIR) + "/cases/cavity/" + name + ".toml",
                   {"solver.pressure_solver=" + solver, "solver.projection=" + projection});
}

void step(benchmark::State& state, const std::string& name, const std::string& solver,
          const std::string& projection = "stabilised") {
  EisphSolver eisph(load(name, solver, projection));
  for (int k = 0; k < 50; ++k) eisph.step();  // leave the impulsive start
  const PhaseTimes before = eisph.phase_times();
  for (auto _ : state) benchmark::DoNotOptimize(eisph.step());
  const PhaseTimes& after = eisph.phase_times();
  const double n = static_cast<double>(state.iterations());
  state.counters["predictor_ms"] = 1e3 * (after.predictor - before.predictor) / n;
  state.counters["poisson_rhs_ms"] = 1e3 * (after.poisson_rhs - before.poisson_rhs) / n;
  state.counters["poisson_solve_ms"] = 1e3 * (after.poisson_solve - before.poisson_solve) / n;
  state.counters["projection_ms"] = 1e3 * (after.projection - before.projection) / n;
  state.counters["particles"] = static_cast<double>(eisph.particles().size());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(eisph.particles().size()) * n, benchmark::Counter::kIsRate);
}

void setup(benchmark::State& state, const std::string& name, const std::string& solver) {
  const CaseConfig config = load(name, solver);
  for (auto _ : state) {
    EisphSolver eisph(config);
    benchmark::DoNotOptimize(eisph.dt());
  }
}

BENCHMARK_CAPTURE(step, Re1000_N110_direct, "re1000_n110", "direct")->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N110_direct_paper_projection, "re1000_n110", "direct", "nonincremental")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N60_direct, "re1000_n60", "direct")->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK_CAPTURE(step, Re1000_N110_cg, "re1000_n110", "cg")->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N110_bicgstab, "re1000_n110", "bicgstab")->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK_CAPTURE(setup, Re1000_N110_direct, "re1000_n110", "direct")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
