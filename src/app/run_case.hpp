// `eisph run`: one case from set-up to its outputs.
#pragma once

#include <filesystem>
#include <stdexcept>

#include "case/case_config.hpp"

namespace eisph {

// Exit statuses of a run (bad input, status 2, is reported before a run starts).
enum RunStatus : int {
  run_ok = 0,           // reached steady state or the end time
  run_diverged = 3,     // non-finite values, speeds far above U_ref, or a step that failed (summary status "failed")
  run_interrupted = 130 // SIGINT / SIGTERM: outputs of the last step written
};

// Runs `config`, writing everything into `out_dir` (created):
//   summary.json, profiles/{vertical,horizontal}_centerline.csv,
//   fields/<case>.pvd with fields/<case>_NNNNNN.vtu snapshots, and
//   checkpoint.bin (the state at the last snapshot, for --restart).
// `restart`: a checkpoint to start from (empty: start from rest). A restarted
// run numbers its snapshots in a series of its own, <case>_from<step>.pvd.
int run_case(const CaseConfig& config, const std::filesystem::path& out_dir,
             const std::filesystem::path& restart = {});

// Thrown when a restart checkpoint does not fit the case (exit status 2).
class RestartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace eisph
