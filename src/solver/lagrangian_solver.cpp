#include "solver/lagrangian_solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "operators/operator_set.hpp"
#include "solver/method_record.hpp"

namespace eisph {

LagrangianSolver::LagrangianSolver(const FlowOptions& options, ParticleSet particles, DomainTest in_domain,
                                   const char* name)
    : options_(options),
      in_domain_(std::move(in_domain)),
      particles_(std::move(particles)),
      kernel_(options.kernel.h_over_dx * particles_.dx),
      inactive_(particles_.size(), false),
      u_ref_(options.reference.velocity),
      l_ref_(options.reference.length),
      nu_(options.fluid.nu),
      force_x_(options.fluid.body_force.x().constant()),  // the reader refuses a field force for lisph, wcsph
      force_y_(options.fluid.body_force.y().constant()) {
  if (!(u_ref_ > 0) || !(l_ref_ > 0))
    throw std::invalid_argument(std::string(name) + ": reference velocity and length must be > 0");
  if (!in_domain_) throw std::invalid_argument(std::string(name) + ": no domain test");
  if (!options.fluid.body_force.is_constant())
    throw std::invalid_argument(std::string(name) + ": the body force must be constant (fluid.body_force numbers)");
  assign_initial_volumes(particles_, options.kernel);  // eq. 23 on a mesh, then fixed
  state_ = initial_flow_state(particles_);            // walls and inlets moving from t = 0, outlets at their pressure
}

void LagrangianSolver::finish_setup() {
  setup_seconds_ = seconds_since(setup_start_);
}

void LagrangianSolver::set_state(FlowState state) {
  const auto n = state_.u.size();
  if (state.u.size() != n || state.v.size() != n || state.p.size() != n)
    throw std::invalid_argument("set_state: field sizes do not match the particles");
  state_ = std::move(state);
}

void LagrangianSolver::set_positions(const std::vector<double>& x, const std::vector<double>& y,
                                     const std::vector<bool>& inactive) {
  if (x.size() != particles_.size() || y.size() != particles_.size() || inactive.size() != particles_.size())
    throw std::invalid_argument("set_positions: array sizes do not match the particles");
  particles_.x = x;
  particles_.y = y;
  inactive_ = inactive;
  loss_.crossed_wall = static_cast<std::size_t>(std::count(inactive_.begin(), inactive_.end(), true));
}

std::optional<ParticlePlacement> LagrangianSolver::placement() const {
  return ParticlePlacement{particles_.x, particles_.y, inactive_, loss_};
}

void LagrangianSolver::set_placement(const ParticlePlacement& placement) {
  set_positions(placement.x, placement.y, placement.inactive);
  if (placement.loss) loss_ = *placement.loss;
}

void LagrangianSolver::end_of_step() {
  state_.time += dt_;
  ++state_.step;
  loss_.pushed_off_wall += wall_guard_.apply(particles_, inactive_, state_.u, state_.v);
  take_out_lost_particles(particles_, in_domain_, inactive_, state_, loss_);
}

Eigen::VectorXd LagrangianSolver::fluid_indicator(const ParticleSet& ps) {
  Eigen::VectorXd fluid = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(ps.size()));
  for (std::size_t a = 0; a < ps.size(); ++a)
    if (ps.kind[a] == ParticleKind::fluid) fluid[static_cast<Eigen::Index>(a)] = 1.0;
  return fluid;
}

}  // namespace eisph
