// The flow solvers' options of a case (solver/flow_options.hpp): its
// [solver], [kernel], [fluid] and [reference], the solvers' part of [time],
// and the bodies of its domain. The one place the case file reaches the
// solvers.
#pragma once

#include "case/case_config.hpp"
#include "solver/flow_options.hpp"

namespace eisph {

FlowOptions flow_options_from(const CaseConfig& config);

}  // namespace eisph
