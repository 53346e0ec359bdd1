// eisph: Eulerian incompressible SPH for internal flows.
//   eisph run CASE.toml [--out DIR] [--set KEY=VALUE]...
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/parallel_run.hpp"
#include "app/run_case.hpp"
#include "case/case_reader.hpp"
#include "geometry/channel.hpp"
#include "linalg/petsc_session.hpp"

namespace {

// The rank count mpirun gives this process (openmpi, MPICH/PMI), 1 without it.
int launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) return std::atoi(value);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  // PETSc (the amg, gamg and mumps pressure solvers) starts on first use and
  // is finalised when main returns. Under mpirun -np N (N > 1) it starts now,
  // on every rank (app/parallel_run.hpp); rank 0 prints and writes, the
  // others compute the same run in step and stay silent.
  const eisph::PetscSession petsc;
  if (launched_ranks() > 1) {
    try {
      eisph::petsc_require();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "eisph: error: %s\n", e.what());
      return 1;
    }
  }
  const bool root = eisph::process_rank() == 0;
  if (!root && std::freopen("/dev/null", "w", stdout) == nullptr) return 1;
  const auto fail = [root](const char* prefix, const char* what, int status) {
    if (root) std::fprintf(stderr, "eisph: %s%s\n", prefix, what);
    return status;
  };
  CLI::App app{"eisph: Eulerian incompressible SPH solver for internal flows"};
  app.set_version_flag("--version", std::string("eisph ") + EISPH_VERSION);
  app.require_subcommand(1);

  std::string case_file, out_dir, restart;
  std::vector<std::string> overrides;
  auto* run = app.add_subcommand("run", "run a case to steady state or its end time");
  run->add_option("case", case_file, "case file (TOML)")->required();
  run->add_option("--out,-o", out_dir, "output directory (default: out/<case name>)");
  run->add_option("--set,-s", overrides, "override a case-file key, e.g. --set fluid.nu=0.0025")
      ->take_all()
      ->allow_extra_args(false);
  run->add_option("--restart", restart, "start from a checkpoint written by an earlier run (DIR/checkpoint.bin)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = root ? app.exit(e) : e.get_exit_code();
    return status == 0 ? 0 : 2;
  }

  eisph::CaseConfig config;
  std::vector<std::string> parallel_notes;
  try {
    config = eisph::read_case(case_file, overrides);
    parallel_notes = eisph::distribute_linear_solvers(config, eisph::process_count());
  } catch (const eisph::CaseError& e) {
    return fail("", e.what(), 2);
  }
  for (const std::string& note : parallel_notes) std::printf("%s\n", note.c_str());
  try {
    const std::filesystem::path out = out_dir.empty() ? std::filesystem::path("out") / config.name : std::filesystem::path(out_dir);
    return eisph::run_case(config, out, restart);
  } catch (const eisph::GeometryError& e) {
    // Bad input found when the particles are made (a [mesh] case's mesh, say).
    return fail("", e.what(), 2);
  } catch (const eisph::RestartError& e) {
    return fail("", e.what(), 2);
  } catch (const std::exception& e) {
    if (eisph::process_count() == 1) return fail("error: ", e.what(), 1);
    // On several ranks an error during the run may be this rank's alone
    // (rank 0 writes the outputs): every rank that meets it says so, and the
    // first ends them all, rather than leave the others in a collective solve.
    std::fprintf(stderr, "eisph (rank %d of %d): error: %s\n", eisph::process_rank(), eisph::process_count(), e.what());
    eisph::abort_all_processes(1);
  }
}
