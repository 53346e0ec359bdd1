// Speed of the EISPH step on the cavity. For each case: seconds per step and
// its split into predictor, Poisson right-hand side, Poisson solve and
// projection (counters in ms; in steady mode the projection includes the
// Anderson update and the residual), particle-steps per second, and the
// set-up (neighbours, operators, pressure factorisation). Time stepping:
//   steady     the shipped case (pseudo-time at CFL 6, Anderson acceleration)
//   transient  semi-implicit BDF2 at CFL 1
//   explicit   the paper's explicit predictor, eq. 22 with C_t = 0.2
//   build/eisph_bench [--benchmark_filter=Re1000_N110]
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "case/case_reader.hpp"
#include "linalg/petsc_session.hpp"
#include "solver/eisph_solver.hpp"

namespace {

using namespace eisph;

// A shipped cavity case with the given pressure solver, projection scheme and time stepping.
CaseConfig load(const std::string& name, const std::string& solver, const std::string& projection = "stabilised",
                const std::string& stepping = "steady") {
  std::vector<std::string> sets = {"solver.pressure_solver=" + solver, "solver.projection=" + projection};
  if (stepping == "transient") sets.insert(sets.end(), {"time.mode=transient", "time.cfl=1"});
  if (stepping == "explicit") sets.insert(sets.end(), {"time.mode=transient", "solver.momentum=explicit"});
  return read_case(std::string(EISPH_SOURCE_DIR) + "/cases/cavity/" + name + ".toml", sets);
}

void step(benchmark::State& state, const std::string& name, const std::string& solver,
          const std::string& projection = "stabilised", const std::string& stepping = "steady") {
  const CaseConfig config = load(name, solver, projection, stepping);
  EisphSolver eisph(flow_options_from(config), make_case_particles(config));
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
    EisphSolver eisph(flow_options_from(config), make_case_particles(config));
    benchmark::DoNotOptimize(eisph.dt());
  }
}

BENCHMARK_CAPTURE(step, Re1000_N110_direct_steady, "re1000_n110", "direct")->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N110_direct_transient, "re1000_n110", "direct", "stabilised", "transient")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N110_direct_explicit, "re1000_n110", "direct", "stabilised", "explicit")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N110_direct_paper_projection, "re1000_n110", "direct", "nonincremental", "explicit")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N60_direct_steady, "re1000_n60", "direct")->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK_CAPTURE(step, Re1000_N110_cg, "re1000_n110", "cg", "stabilised", "explicit")->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK_CAPTURE(step, Re1000_N110_bicgstab, "re1000_n110", "bicgstab", "stabilised", "explicit")->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK_CAPTURE(setup, Re1000_N110_direct, "re1000_n110", "direct")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

// A PetscSession, as in the app and the tests: lisph's default pressure
// solve (amg) starts PETSc (linalg/petsc_session.hpp).
int main(int argc, char** argv) {
  const eisph::PetscSession petsc;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
