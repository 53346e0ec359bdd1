#include "app/case_flow_options.hpp"

namespace eisph {

FlowOptions flow_options_from(const CaseConfig& config) {
  FlowOptions options;
  options.solver = config.solver;
  options.time = config.time;  // the TimeSteppingOptions of [time]
  options.fluid = config.fluid;
  options.reference = config.reference;
  options.kernel = config.kernel;
  options.bodies = config.geometry.bodies;
  return options;
}

}  // namespace eisph
