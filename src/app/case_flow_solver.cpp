#include "app/case_flow_solver.hpp"

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"

namespace eisph {

std::unique_ptr<FlowSolver> make_case_flow_solver(const CaseConfig& config) {
  CaseDomain domain = make_case_domain(config);
  return make_flow_solver(flow_options_from(config), std::move(domain.particles), std::move(domain.in_fluid));
}

}  // namespace eisph
