// The flow solver of a case in one call: make_flow_solver on the case's
// particles and, for the Lagrangian methods, its fluid region
// (make_case_domain), with its options (flow_options_from). For the tests and
// benchmarks; the run (app/run_case.cpp) keeps the domain for its outputs.
#pragma once

#include <memory>

#include "case/case_config.hpp"
#include "solver/flow_solver.hpp"

namespace eisph {

std::unique_ptr<FlowSolver> make_case_flow_solver(const CaseConfig& config);

}  // namespace eisph
