#include "solver/eisph_solver.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "geometry/case_particles.hpp"
#include "solver/time_step.hpp"

namespace eisph {

namespace {

using Clock = std::chrono::steady_clock;

PoissonSolver make_poisson_solver(const SparseMatrix& laplacian, const BoundaryConditions& boundary,
                                  const ParticleSet& particles, const CaseConfig::Solver& settings) {
  PressureSystem system = fold_pressure_system(laplacian, boundary, particles);
  // Without an outlet the domain is closed and p is fixed up to a constant
  // (mean_weights set); an outlet makes A nonsingular (mean_weights empty).
  return PoissonSolver(std::move(system.A), std::move(system.A_s), settings, std::move(system.mean_weights));
}

}  // namespace

EisphSolver::EisphSolver(const CaseConfig& config)
    : config_(config),
      particles_(make_case_particles(config)),
      kernel_(config.kernel.h_over_dx * particles_.dx),
      operators_(build_sph_operators(particles_, config.kernel, config.solver.pressure_gradient)),
      boundary_(particles_, config.solver.dummy_velocity, config.solver.outlet_pressure, kernel_.h()),
      poisson_(make_poisson_solver(laplacian_, boundary_, particles_, config.solver)),
      u_ref_(config.reference.velocity),
      l_ref_(config.reference.length),
      rho_(config.fluid.rho),
      nu_(config.fluid.nu),
      force_x_(config.fluid.body_force_x),
      force_y_(config.fluid.body_force_y) {
  if (!(u_ref_ > 0) || !(l_ref_ > 0)) throw std::invalid_argument("EisphSolver: reference velocity and length must be > 0");
  dt_ = eisph_time_step(config.time.courant, kernel_.h(), u_ref_, nu_);
  const auto n = static_cast<Eigen::Index>(particles_.size());
  momentum_mask_ = Eigen::VectorXd::Zero(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    const ParticleKind k = particles_.kind[static_cast<std::size_t>(a)];
    if (k == ParticleKind::fluid || k == ParticleKind::outlet) momentum_mask_[a] = 1.0;
  }
  state_.u = Eigen::VectorXd::Zero(n);
  state_.v = Eigen::VectorXd::Zero(n);
  state_.p = boundary_.pressure_offset();        // outlets at their pressure, the rest 0
  boundary_.apply_velocity(state_.u, state_.v);  // fluid at rest; walls and inlets moving from t = 0
  fixed_source_ = boundary_.unknown_rows() * (laplacian_ * boundary_.pressure_offset());
  const auto& unknowns = boundary_.unknown_particles();
  wall_rows_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(unknowns.size()));
  for (std::size_t k = 0; k < unknowns.size(); ++k)
    if (particles_.kind[static_cast<std::size_t>(unknowns[k])] != ParticleKind::fluid)  // wall or inlet
      wall_rows_[static_cast<Eigen::Index>(k)] = 1.0;
  fluid_rows_ = Eigen::VectorXd::Ones(wall_rows_.size()) - wall_rows_;
  if (config.solver.projection == ProjectionScheme::stabilised) {
    const double t_ref = eisph_time_step(1.0, kernel_.h(), u_ref_, nu_);  // min(0.4 h/U, 0.125 h^2/nu)
    tau_ = config.solver.pressure_stabilisation * t_ref;
    omega_ = std::min(1.0, dt_ / tau_);
    // The closed cavity's incompatible part is removed along z = 1 on fluid
    // rows and dt/t_ref on wall rows: the fluid rows carry 1/dt and the wall
    // rows do not, so this keeps the steady state free of dt.
    if (poisson_.singular()) poisson_.set_compatibility_shift(fluid_rows_ + (dt_ / t_ref) * wall_rows_);
  }
  setup_seconds_ = seconds_since(setup_start_);
}

void EisphSolver::set_state(FlowState state) {
  if (state.u.size() != state_.u.size() || state.v.size() != state_.u.size() || state.p.size() != state_.u.size())
    throw std::invalid_argument("EisphSolver::set_state: field sizes do not match the particles");
  state_ = std::move(state);
}

StepResult EisphSolver::step() {
  const Eigen::VectorXd& u = state_.u;
  const Eigen::VectorXd& v = state_.v;
  const bool stabilised = config_.solver.projection == ProjectionScheme::stabilised;
  StepResult result;

  // 1. Predictor, explicit (eqs. 18, 19):
  //    u* = u^n + dt [ nu L u^n - div(u^n u^n) + F ]   (stabilised: - dt/rho G p^n)
  auto start = Clock::now();
  u_star_ = u + dt_ * (nu_ * (laplacian_ * u) - divergence_.x * u.cwiseProduct(u) - divergence_.y * v.cwiseProduct(u));
  v_star_ = v + dt_ * (nu_ * (laplacian_ * v) - divergence_.x * u.cwiseProduct(v) - divergence_.y * v.cwiseProduct(v));
  if (force_x_ != 0.0) u_star_.array() += dt_ * force_x_;
  if (force_y_ != 0.0) v_star_.array() += dt_ * force_y_;
  if (stabilised) {
    grad_px_ = gradient_.x * state_.p;
    grad_py_ = gradient_.y * state_.p;
    u_star_ -= (dt_ / rho_) * grad_px_;
    v_star_ -= (dt_ / rho_) * grad_py_;
  }
  boundary_.apply_velocity(u_star_, v_star_);  // walls and inlets hold theirs; dummies by their rule
  times_.predictor += seconds_since(start);

  // 2. Pressure Poisson equation on fluid and boundary particles, A q = rhs:
  //    paper       q = p^{n+1}:        A q = rho/dt D u* - S L p_fixed
  //    stabilised  q = p^{n+1} - p^n:  see add_stabilised_source()
  start = Clock::now();
  rhs_ = (rho_ / dt_) * (boundary_.unknown_rows() * (divergence_.x * u_star_ + divergence_.y * v_star_));
  if (stabilised) add_stabilised_source(rhs_);
  else rhs_ -= fixed_source_;
  times_.poisson_rhs += seconds_since(start);
  start = Clock::now();
  // Initial guess (iterative solvers) and, for cg, the dummies' lagged value:
  // the previous pressure (paper), or a zero increment (stabilised: the
  // dummies' pressure p^n is already in the source).
  if (stabilised) q_.setZero(rhs_.size());
  else if (q_.size() == 0) q_ = boundary_.unknown_rows() * state_.p;
  result.poisson = poisson_.solve(rhs_, q_);
  times_.poisson_solve += seconds_since(start);

  // 3. Projection: u^{n+1} = u* - dt/rho G q, with q on every particle (P q:
  //    dummies take it from the particles they depend on).
  start = Clock::now();
  q_all_ = boundary_.pressure_prolongation() * q_;
  Eigen::VectorXd u_new = u_star_ - (dt_ / rho_) * (gradient_.x * q_all_);
  Eigen::VectorXd v_new = v_star_ - (dt_ / rho_) * (gradient_.y * q_all_);
  boundary_.apply_velocity(u_new, v_new);
  const Eigen::ArrayXd change = ((u_new - u).array().square() + (v_new - v).array().square()).sqrt() * momentum_mask_.array();
  result.steady_residual = change.maxCoeff() * l_ref_ / (dt_ * u_ref_ * u_ref_);
  result.max_speed = ((u_new.array().square() + v_new.array().square()).sqrt() * momentum_mask_.array()).maxCoeff();
  state_.u = std::move(u_new);
  state_.v = std::move(v_new);
  if (stabilised) state_.p += q_all_;          // p^n already holds p_fixed
  else state_.p = q_all_ + boundary_.pressure_offset();
  state_.time += dt_;
  ++state_.step;
  times_.projection += seconds_since(start);
  return result;
}

// The stabilised projection. With Q = L - D~G (D~ = D with the dummies'
// velocity rule, so D~G is the divergence of the pressure-gradient
// correction as the projection applies it), the increment q = p^{n+1} - p^n
// solves
//   fluid rows  A q = omega [ rho/dt D u* - tau/dt Q p^n ]
//   wall rows   A q = omega [ - L p^n ]
// At steady state (q = 0) this gives, whatever dt is,
//   rho (grad p) = the predictor's forces,  D u = tau/rho Q p  on fluid rows,
//   L p = 0 on wall rows,
// i.e. the paper's steady state with the fixed time tau in place of dt, and
// a homogeneous Neumann-like condition for p at walls. The paper's wall rows
// (D u = 0 at wall particles, where the lid corners make it inconsistent)
// are what makes the plain incremental scheme drift. tau is a fraction of
// the time-step scale of eq. 22, so the stabilisation D u = tau/rho Q p
// vanishes with h (pressure stabilisation in the sense of Brezzi-Pitkaranta).
// omega = min(1, dt/tau) under-relaxes when dt < tau (the increment is
// unstable for tau > 2 dt without it).
void EisphSolver::add_stabilised_source(Eigen::VectorXd& rhs) {
  const Eigen::VectorXd lp = boundary_.unknown_rows() * (laplacian_ * state_.p);  // L p^n (dummies hold P q)
  boundary_.apply_homogeneous(grad_px_, grad_py_);                                // B G p^n
  const Eigen::VectorXd dgp = boundary_.unknown_rows() * (divergence_.x * grad_px_ + divergence_.y * grad_py_);
  rhs -= (tau_ / dt_) * (lp - dgp);
  rhs = omega_ * (rhs.cwiseProduct(fluid_rows_) - lp.cwiseProduct(wall_rows_));
}

}  // namespace eisph
