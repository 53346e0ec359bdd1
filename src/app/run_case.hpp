// `eisph run`: one case from set-up to its outputs.
#pragma once

#include <filesystem>

#include "case/case_config.hpp"

namespace eisph {

// Exit statuses of a run (bad input, status 2, is reported before a run starts).
enum RunStatus : int {
  run_ok = 0,           // reached steady state or the end time
  run_diverged = 3,     // non-finite values or speeds far above U_ref
  run_interrupted = 130 // SIGINT / SIGTERM: outputs of the last step written
};

// Runs `config`, writing everything into `out_dir` (created):
//   summary.json, profiles/{vertical,horizontal}_centerline.csv,
//   fields/<case>.pvd with fields/<case>_NNNNNN.vtu snapshots.
int run_case(const CaseConfig& config, const std::filesystem::path& out_dir);

}  // namespace eisph
