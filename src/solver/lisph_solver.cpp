#include "solver/lisph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "boundary/boundary_conditions.hpp"
#include "boundary/pressure_rows.hpp"
#include "operators/operator_set.hpp"
#include "linalg/krylov_pressure_solver.hpp"
#include "linalg/poisson_solver.hpp"
#include "solver/time_step.hpp"

namespace eisph {

namespace {

using Clock = std::chrono::steady_clock;

KrylovPressureOptions krylov_options(const MethodOptions& solver) {
  KrylovPressureOptions options;
  if (solver.lisph_pressure_solver == PressureSolver::amg) options.kind = PressureSolver::amg;
  options.petsc_options = solver.petsc_options;
  options.tolerance = solver.lisph_tolerance;
  options.max_iterations = solver.max_iterations;
  options.preconditioner = solver.preconditioner;
  return options;
}

}  // namespace

LisphSolver::LisphSolver(const FlowOptions& options, ParticleSet particles, DomainTest in_domain)
    : LagrangianSolver(options, std::move(particles), std::move(in_domain), "LisphSolver"),
      rho_(options.fluid.rho),
      krylov_(krylov_options(options.solver)) {
  dt_nominal_ = dt_ = eisph_time_step(options.time.courant, kernel_.h(), u_ref_, nu_);  // eq. 22; C_t = 1 unless the case sets it
  tau_ = options.solver.lisph_stabilisation * eisph_time_step(1.0, kernel_.h(), u_ref_, nu_);
  singular_ = particles_.count(ParticleKind::outlet) == 0;  // until the first step builds the matrix
  finish_setup();
}

StepResult LisphSolver::take_step(double max_dt) {
  dt_ = landing_step(dt_nominal_, max_dt);
  StepResult result;
  ActiveSet active = active_particles(particles_, inactive_);
  ParticleSet& ps = active.particles;
  Eigen::VectorXd u = gather(state_.u, active), v = gather(state_.v, active);
  const Eigen::VectorXd fluid = fluid_indicator(ps);
  const std::vector<double> x_n = ps.x, y_n = ps.y;

  // 0. Positions advanced: x* = x^n + dt u^n (fluid).
  for (std::size_t a = 0; a < ps.size(); ++a) {
    if (ps.kind[a] != ParticleKind::fluid) continue;
    const auto e = static_cast<Eigen::Index>(a);
    ps.x[a] = wrap_periodic(ps, x_n[a] + dt_ * u[e]);
    ps.y[a] = y_n[a] + dt_ * v[e];
  }

  // 1. Rebuild at x*: pairs, D, G, L, boundary maps; then A = S L P and its factorisation.
  auto start = Clock::now();
  // Volumes as they are: V_a = m_a / rho, fixed (eq. 23 once, at the start, on a mesh).
  const SphOperators op = build_sph_operators(ps, options_.kernel, options_.solver.pressure_gradient, VolumeRule::keep);
  // A fluid particle alone in a void (no particle within its support) would
  // make the pressure matrix singular: it is taken out, counted, and the step
  // starts again without it.
  std::size_t alone = 0;
  for (std::size_t a = 0; a < ps.size(); ++a) {
    if (ps.kind[a] != ParticleKind::fluid || op.pairs.offset[a + 1] > op.pairs.offset[a]) continue;
    take_out_particle(static_cast<std::size_t>(active.index[a]), ps.x[a], ps.y[a], inactive_, state_, loss_);
    ++alone;
  }
  if (alone > 0) {
    loss_.isolated += alone;
    times_.neighbours_operators += seconds_since(start);
    return take_step(max_dt);
  }
  const BoundaryConditions boundary(ps, options_.solver.dummy_velocity, options_.solver.outlet_pressure, kernel_.h());
  times_.neighbours_operators += seconds_since(start);
  start = Clock::now();
  // bicgstab, amg: a Krylov solve warm-started from the last step
  // (KrylovPressureSolver), of A folded row by row (boundary/pressure_rows.hpp);
  // direct: PoissonSolver, its set-up (an LU) every step.
  PoissonSolverOptions settings;
  settings.kind = options_.solver.lisph_pressure_solver;
  settings.tolerance = options_.solver.lisph_tolerance;
  settings.max_iterations = options_.solver.max_iterations;
  const bool krylov = settings.kind == PressureSolver::bicgstab || settings.kind == PressureSolver::amg;
  std::optional<PoissonSolver> poisson;
  if (krylov) {
    const bool with_A_s = settings.kind == PressureSolver::bicgstab && options_.solver.preconditioner == Preconditioner::ic;
    PressureRows system = fold_pressure_rows(op.laplacian, boundary, ps, with_A_s);
    krylov_.set_matrix(std::move(system.A), system.A_s, std::move(system.mean_weights));
    poisson_setup_seconds_ = krylov_.setup_seconds();
    singular_ = krylov_.singular();
  } else {
    PressureSystem system = fold_pressure_system(op.laplacian, boundary, ps);
    poisson.emplace(std::move(system.A), std::move(system.A_s), settings, std::move(system.mean_weights));
    poisson_setup_seconds_ = poisson->setup_seconds();
    singular_ = poisson->singular();
  }
  times_.factorisation += seconds_since(start);
  pair_count_ = op.pairs.size();
  unknowns_ = boundary.unknown_particles().size();
  interpolated_mirrors_ = boundary.interpolated_mirror_points();
  loss_.near_wall = count_near_wall(ps, op.pairs, 0.1 * ps.dx);

  // 2. Predictor, Lagrangian (no convective term): u* = u^n + dt (nu L u^n + F).
  start = Clock::now();
  boundary.apply_velocity(u, v);  // the dummies' values at their new mirror points
  Eigen::VectorXd u_star = u + dt_ * nu_ * (op.laplacian * u);
  Eigen::VectorXd v_star = v + dt_ * nu_ * (op.laplacian * v);
  if (force_x_ != 0.0) u_star.array() += dt_ * force_x_;
  if (force_y_ != 0.0) v_star.array() += dt_ * force_y_;
  // stabilised: p^n on the particles as they are now (the dummies' by the
  // prolongation) and u* carrying -dt/rho G p^n.
  const bool stabilised = options_.solver.lisph_projection == ProjectionScheme::stabilised;
  Eigen::VectorXd p_n, gpx, gpy;
  if (stabilised) {
    p_n = boundary.pressure_prolongation() * (boundary.unknown_rows() * gather(state_.p, active)) +
          boundary.pressure_offset();
    gpx = op.gradient().x * p_n;
    gpy = op.gradient().y * p_n;
    u_star -= (dt_ / rho_) * gpx;
    v_star -= (dt_ / rho_) * gpy;
  }
  boundary.apply_velocity(u_star, v_star);
  times_.predictor += seconds_since(start);

  // 3. Pressure Poisson equation: A p^{n+1} = rho/dt S D u* - S L p_fixed.
  start = Clock::now();
  Eigen::VectorXd rhs = (rho_ / dt_) * (boundary.unknown_rows() * (op.divergence().x * u_star + op.divergence().y * v_star));
  const auto& unknowns = boundary.unknown_particles();
  if (stabilised) {
    // q = p^{n+1} - p^n; fluid rows omega [rho/dt D u* - tau/dt (L - D~G) p^n],
    // wall rows -omega L p^n (see the header).
    const Eigen::VectorXd lp = boundary.unknown_rows() * (op.laplacian * p_n);
    boundary.apply_homogeneous(gpx, gpy);  // B G p^n: D~ G p^n
    const Eigen::VectorXd dgp = boundary.unknown_rows() * (op.divergence().x * gpx + op.divergence().y * gpy);
    const double tau = std::max(tau_, dt_);  // tau = dt: the nonincremental scheme's pressure (see the header)
    rhs -= (tau / dt_) * (lp - dgp);
    for (std::size_t k = 0; k < unknowns.size(); ++k)
      if (ps.kind[static_cast<std::size_t>(unknowns[k])] != ParticleKind::fluid)
        rhs[static_cast<Eigen::Index>(k)] = -lp[static_cast<Eigen::Index>(k)];
    rhs *= dt_ / tau;  // omega = min(1, dt/tau)
  } else {
    rhs -= boundary.unknown_rows() * (op.laplacian * boundary.pressure_offset());
    for (std::size_t k = 0; k < unknowns.size(); ++k)  // wall and inlet rows: L p = 0 (see the header)
      if (ps.kind[static_cast<std::size_t>(unknowns[k])] != ParticleKind::fluid) rhs[static_cast<Eigen::Index>(k)] = 0.0;
  }
  times_.poisson_rhs += seconds_since(start);
  start = Clock::now();
  // initial guess: p^n (nonincremental), the last increment (stabilised)
  Eigen::VectorXd q = stabilised ? increment_ : Eigen::VectorXd(boundary.unknown_rows() * gather(state_.p, active));
  result.poisson = krylov ? krylov_.solve(rhs, q) : poisson->solve(rhs, q);
  if (stabilised) increment_ = q;
  times_.poisson_solve += seconds_since(start);

  // 4. Projection: u^{n+1} = u* - dt/rho G q, p on every particle = P q + p_fixed
  //    (stabilised: p^{n+1} = p^n + P q, p^n holding p_fixed).
  start = Clock::now();
  const Eigen::VectorXd q_all = boundary.pressure_prolongation() * q;
  const Eigen::VectorXd p = stabilised ? Eigen::VectorXd(p_n + q_all) : Eigen::VectorXd(q_all + boundary.pressure_offset());
  const Eigen::VectorXd& correction = stabilised ? q_all : p;
  Eigen::VectorXd u_new = u_star - (dt_ / rho_) * (op.gradient().x * correction);
  Eigen::VectorXd v_new = v_star - (dt_ / rho_) * (op.gradient().y * correction);
  boundary.apply_velocity(u_new, v_new);
  const Eigen::VectorXd divergence = (op.divergence().x * u_new + op.divergence().y * v_new).cwiseProduct(fluid);
  max_divergence_ = divergence.cwiseAbs().maxCoeff() * l_ref_ / u_ref_;
  rms_divergence_ = std::sqrt(divergence.squaredNorm() / std::max(1.0, fluid.sum())) * l_ref_ / u_ref_;
  measure_step(u, v, u_new, v_new, fluid, dt_, l_ref_, u_ref_, result);

  // 5. Positions updated: x^{n+1} = x^n + dt (u^n + u^{n+1}) / 2 (fluid).
  for (std::size_t a = 0; a < ps.size(); ++a) {
    if (ps.kind[a] != ParticleKind::fluid) continue;
    const auto e = static_cast<Eigen::Index>(a);
    const auto b = static_cast<std::size_t>(active.index[a]);
    particles_.x[b] = wrap_periodic(ps, x_n[a] + 0.5 * dt_ * (u[e] + u_new[e]));
    particles_.y[b] = y_n[a] + 0.5 * dt_ * (v[e] + v_new[e]);
  }
  // 5b. Particle shifting (moving_particles.hpp), with the pairs at x*.
  const Shifting law{options_.solver.particle_shifting, options_.solver.fickian_shifting, options_.kernel.h_over_dx};
  // The shift per step is that of the eq. 22 step at C_t = 1 whatever C_t (see the header).
  const double shift_dt = dt_ / std::min(1.0, options_.time.courant);
  shift_particles(ps, op.pairs, active, law, result.max_speed, shift_dt, u_new, v_new, particles_);
  scatter(u_new, active, state_.u);
  scatter(v_new, active, state_.v);
  scatter(p, active, state_.p);
  times_.projection += seconds_since(start);

  // 6. The wall guard; fluid particles that crossed a wall leave the equations.
  end_of_step();
  return result;
}

}  // namespace eisph
