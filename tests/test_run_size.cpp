// The run-size estimate (case/run_size.hpp): the particle count estimated
// from a case before any particle is made against the particles the
// generator makes, the memory model's shape, the refusals with a given
// machine, and the estimate as the run's first line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "app/case_particles.hpp"
#include "app/run_case.hpp"
#include "case/case_reader.hpp"
#include "case/run_size.hpp"
#include "scratch_dir.hpp"

namespace eisph {
namespace {

namespace fs = std::filesystem;

struct Sized {
  const char* file;
  std::vector<std::string> overrides;
};

// Every shipped [cavity] and [geometry] form at two resolutions, the walls
// (flat, a cosine expression with breaks, a polyline with a step), periodic
// ends and a body: within 2 % of the particles made (measured: 0-1 %).
TEST(RunSize, EstimatedCountIsThatOfTheParticlesMade) {
  const std::vector<Sized> cases = {
      {"cavity/re100_n60.toml", {}},
      {"cavity/re100_n60.toml", {"cavity.n=23", "cavity.dummy_layers=3"}},
      {"duct/uniform.toml", {}},
      {"duct/uniform.toml", {"geometry.dx=0.01"}},
      {"cylinder/uniform.toml", {}},
      {"cylinder/uniform.toml", {"geometry.dx=0.02"}},
      {"step/backward_facing_step.toml", {"geometry.dx=0.005"}},
      {"couette.toml", {}},
      {"couette.toml", {"geometry.dx=0.01"}},
  };
  for (const Sized& c : cases) {
    const CaseConfig config = read_case(fs::path(EISPH_SOURCE_DIR) / "cases" / c.file, c.overrides);
    const double made = static_cast<double>(make_case_particles(config).size());
    const double estimate = estimated_particle_count(config);
    EXPECT_NEAR(estimate / made, 1.0, 0.02) << c.file << (c.overrides.empty() ? "" : " " + c.overrides[0]) << ": made "
                                           << made << ", estimated " << estimate;
  }
  // The cavity's is exact: (n + 1 + 2 dummy_layers)^2.
  const CaseConfig cavity = read_case(fs::path(EISPH_SOURCE_DIR) / "cases" / "cavity" / "re100_n60.toml");
  EXPECT_NEAR(estimated_particle_count(cavity), 69.0 * 69.0, 1e-6);
}

// The fit reproduces the measured peaks it came from (cavity, direct solver)
// within 10 %, grows faster than linearly, and follows the solver.
TEST(RunSize, PeakMemoryFollowsTheMeasuredFit) {
  CaseConfig config;
  const double mib = 1024.0 * 1024.0;
  const std::vector<std::pair<double, double>> measured = {{4761, 77.0}, {14161, 169.4}, {52441, 620.0}, {167281, 2285.3}};
  for (const auto& [particles, peak] : measured)
    EXPECT_NEAR(estimated_peak_bytes(particles, config) / mib / peak, 1.0, 0.1) << particles;
  const double base = estimated_peak_bytes(0, config);
  EXPECT_GT((estimated_peak_bytes(1e6, config) - base) / 1e6, 1.3 * (estimated_peak_bytes(1e4, config) - base) / 1e4);
  const double direct = estimated_peak_bytes(1e5, config);
  config.solver.pressure_solver = PressureSolver::bicgstab;
  EXPECT_GT(estimated_peak_bytes(1e5, config), direct);
  config.solver.pressure_solver = PressureSolver::direct;
  config.solver.method = SolverMethod::wcsph;
  EXPECT_LT(estimated_peak_bytes(1e5, config), 0.3 * direct);
}

TEST(RunSize, RefusesWhatTheMachineOrTheIndicesCannotHold) {
  const double gib = 1024.0 * 1024.0 * 1024.0;
  const MachineMemory small{8 * gib, 4 * gib};
  EXPECT_EQ(run_size_problem(1e5, 2 * gib, small), "");
  EXPECT_EQ(run_size_problem(1e6, 16 * gib, small),
            "about 1e+06 particles need about 16 GiB of memory, more than this machine's 8 GiB");
  const MachineMemory huge{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  EXPECT_EQ(run_size_problem(1e7, 1e12, huge), "");
  const std::string indices = run_size_problem(1e9, 1e15, huge);
  EXPECT_NE(indices.find("more than the 3.36e+07 the solver can index"), std::string::npos) << indices;
  EXPECT_NE(run_size_problem(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), small), "");
  EXPECT_NE(run_size_problem(std::nan(""), std::nan(""), huge), "");
  EXPECT_NE(run_size_text(1e6, 6 * gib, small).find("warning: more than is available now"), std::string::npos);
  EXPECT_EQ(run_size_text(1e5, 2 * gib, small).find("warning"), std::string::npos);
  const MachineMemory here = machine_memory();
  EXPECT_GT(here.total, 64 * 1024.0 * 1024.0);
  EXPECT_GT(here.available, 0);
  EXPECT_LE(here.available, here.total);
  EXPECT_EQ(spacing_problem(1e-3), "");
  EXPECT_NE(spacing_problem(1e-61), "");
  EXPECT_NE(spacing_problem(1e61), "");
}

using RunSizeLine = testing::ScratchDirTest;

TEST_F(RunSizeLine, TheRunSaysFirstHowBigItIs) {
  const fs::path file = write_file("tiny.toml", "[cavity]\nn = 8\n[time]\nend = 0.01\n");
  const CaseConfig config = read_case(file);
  ::testing::internal::CaptureStdout();
  const int status = run_case(config, dir_ / "out");
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(status, run_ok);
  EXPECT_EQ(out.rfind("eisph: case 'tiny': about 289 particles, peak memory about ", 0), 0u) << out;
}

}  // namespace
}  // namespace eisph
