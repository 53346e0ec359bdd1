#include "app/case_flow_solver.hpp"

#include "app/case_flow_options.hpp"
#include "app/case_particles.hpp"
#include "geometry/fluid_region.hpp"

namespace eisph {

std::unique_ptr<FlowSolver> make_case_flow_solver(const CaseConfig& config) {
  const double tolerance = 1e-9 * config.geometry.dx;
  DomainTest in_domain = [geometry = config.geometry, tolerance](double x, double y) {
    return in_fluid(geometry, x, y, tolerance);
  };
  return make_flow_solver(flow_options_from(config), make_case_particles(config), std::move(in_domain));
}

}  // namespace eisph
