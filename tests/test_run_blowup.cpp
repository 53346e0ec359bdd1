// run_case on a run that blows up: everything written at the end (profiles,
// forces and summary, snapshot and checkpoint) is the last good state's, the
// same bytes a run that stops at that step writes. With moving particles
// (lisph) also the positions: the outputs of the last good state are sampled
// where its particles were, not where the diverged step left them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "app/run_case.hpp"
#include "case/case_reader.hpp"
#include "scratch_dir.hpp"

namespace eisph {
namespace {

namespace fs = std::filesystem;

// An 8 x 8 cavity at Re = 1e5 with C_t = 1: explicit convection with almost
// no viscosity (eisph: the explicit predictor), which diverges within ~100
// steps (eisph: step 97, max fluid speed 29 U > 20 U; lisph with
// blowup_factor 2: step 52).
constexpr const char* blowing_cavity = R"toml([cavity]
n = 8
[fluid]
nu = 1e-5
[time]
courant = 1.0
end = 50.0
[solver]
method = "{}"
{}
[output]
log_every = 10
snapshot_interval = 1000.0
blowup_factor = {}
)toml";

class RunBlowup : public testing::ScratchDirTest {
 protected:
  // Runs the cavity with `overrides` into dir_/name; returns its summary.
  nlohmann::json run(const std::string& method, double blowup_factor, const std::string& name,
                     const std::vector<std::string>& overrides, int expected_status) const {
    const fs::path file = write_file("cavity.toml", fmt::format(blowing_cavity, method, method == "eisph" ? "momentum = \"explicit\"" : "", blowup_factor));
    const CaseConfig config = read_case(file, overrides);
    EXPECT_EQ(run_case(config, dir_ / name), expected_status) << name;
    return nlohmann::json::parse(testing::read_file(dir_ / name / "summary.json"));
  }

  // The diverged run and a run of the same case stopped at its last good step
  // write the same profiles, forces, snapshot and checkpoint.
  void expect_last_good_outputs(const std::string& method, double blowup_factor) const {
    const nlohmann::json blown = run(method, blowup_factor, "blown", {}, run_diverged);
    ASSERT_EQ(blown["status"], "diverged");
    const long last_good = blown["steps"];
    ASSERT_GT(last_good, 5);
    const double time = blown["simulated_time"];
    const nlohmann::json stopped =
        run(method, blowup_factor, "stopped", {fmt::format("time.end={:.17g}", time)}, run_ok);
    ASSERT_EQ(stopped["status"], "end_time");
    ASSERT_EQ(stopped["steps"], last_good);
    for (const char* file : {"profiles/vertical_centerline.csv", "profiles/horizontal_centerline.csv",
                             "fields/cavity_000001.vtu", "checkpoint.bin"}) {
      const std::string written = testing::read_file(dir_ / "blown" / file);
      ASSERT_FALSE(written.empty()) << file;
      EXPECT_TRUE(written == testing::read_file(dir_ / "stopped" / file)) << file << " is not the last good state's";
    }
    EXPECT_EQ(blown["forces"], stopped["forces"]);
    EXPECT_EQ(blown["particles_lost"], stopped["particles_lost"]);
    EXPECT_EQ(blown["simulated_time"], stopped["simulated_time"]);
    // The profile's speeds are those of a state that did not blow up.
    const double limit = blowup_factor * 1.0;  // U_ref = lid velocity = 1
    const std::string profile = testing::read_file(dir_ / "blown" / "profiles/vertical_centerline.csv");
    std::size_t at = profile.find('\n') + 1;
    while (at < profile.size()) {
      const std::size_t end = profile.find('\n', at);
      const std::string row = profile.substr(at, end - at);
      double x = 0, y = 0, u = 0, v = 0;
      ASSERT_EQ(std::sscanf(row.c_str(), "%lf,%lf,%lf,%lf", &x, &y, &u, &v), 4) << row;
      EXPECT_LE(std::hypot(u, v), 1.05 * limit) << row;
      at = end + 1;
    }
  }
};

TEST_F(RunBlowup, FixedParticlesWriteTheLastGoodState) { expect_last_good_outputs("eisph", 20.0); }

TEST_F(RunBlowup, MovingParticlesWriteTheLastGoodStateOnItsPositions) { expect_last_good_outputs("lisph", 2.0); }

}  // namespace
}  // namespace eisph
