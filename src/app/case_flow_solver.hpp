// The flow solver of a case in one call: make_flow_solver on the case's
// particles (make_case_particles), its options (flow_options_from) and, for
// the Lagrangian methods, the fluid region of its [geometry] or [cavity]. For
// the tests and benchmarks; the run (app/run_case.cpp) makes the particles
// and the domain itself.
#pragma once

#include <memory>

#include "case/case_config.hpp"
#include "solver/flow_solver.hpp"

namespace eisph {

std::unique_ptr<FlowSolver> make_case_flow_solver(const CaseConfig& config);

}  // namespace eisph
