#include "solver/wcsph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "boundary/boundary_conditions.hpp"
#include "operators/operator_set.hpp"
#include "solver/time_step.hpp"

namespace eisph {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double tait_gamma = 7.0;

}  // namespace

WcsphSolver::WcsphSolver(const FlowOptions& options, ParticleSet particles, DomainTest in_domain)
    : LagrangianSolver(options, std::move(particles), std::move(in_domain), "WcsphSolver"),
      rho0_(options.fluid.rho),
      delta_(options.solver.delta_sph),
      alpha_(options.solver.artificial_viscosity),
      scheme_(options.solver.wcsph_scheme) {
  c_ = options.solver.sound_speed > 0 ? options.solver.sound_speed : 10 * u_ref_;  // 0: not read from a file
  tait_b_ = rho0_ * c_ * c_ / tait_gamma;
  dt_nominal_ = dt_ = wcsph_time_step(options.time.courant, kernel_.h(), c_, u_ref_, nu_);
  const auto n = static_cast<Eigen::Index>(particles_.size());
  mass_ = rho0_ * Eigen::Map<const Eigen::VectorXd>(particles_.volume.data(), n);
  rho_ = Eigen::VectorXd::Constant(n, rho0_);
  if (scheme_ != WcsphScheme::classic) {
    p0_ = rho0_ * c_ * c_;
    nu_edac_ = options.solver.edac_alpha * kernel_.h() * c_ / 8.0;
    pb_ = options.solver.background_pressure * p0_;
    // m_a = rho0 / sigma_a(t = 0): the initial distribution is at rho0 exactly.
    const NeighbourPairs pairs = find_neighbour_pairs(particles_, options_.kernel.h_over_dx);
    for (std::size_t a = 0; a < particles_.size(); ++a) {
      if (particles_.kind[a] != ParticleKind::fluid) continue;
      const double h_a = smoothing_length(particles_, a, options_.kernel.h_over_dx);
      double sigma = kernel_.value(0.0) * std::pow(kernel_.h() / h_a, 2);
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) sigma += pairs.w[k];
      mass_[static_cast<Eigen::Index>(a)] = rho0_ / sigma;
    }
    ax_ = ay_ = bx_ = by_ = Eigen::VectorXd::Zero(n);
    uh_ = state_.u;
    vh_ = state_.v;
  }
  finish_setup();
}

WcsphSolver::~WcsphSolver() = default;

double WcsphSolver::pressure_of(double rho) const { return tait_b_ * (std::pow(rho / rho0_, tait_gamma) - 1.0); }
double WcsphSolver::density_of(double p) const { return rho0_ * std::pow(1.0 + p / tait_b_, 1.0 / tait_gamma); }

void WcsphSolver::set_state(FlowState state) {
  LagrangianSolver::set_state(std::move(state));
  if (scheme_ != WcsphScheme::classic) {  // the rates and densities follow from the positions (edac: and p)
    uh_ = state_.u;
    vh_ = state_.v;
    have_rates_ = false;
    return;
  }
  for (Eigen::Index a = 0; a < rho_.size(); ++a) rho_[a] = density_of(state_.p[a]);
}

double WcsphSolver::max_density_deviation() const {
  double d = 0;
  for (std::size_t a = 0; a < particles_.size(); ++a)
    if (particles_.kind[a] == ParticleKind::fluid && !inactive_[a])
      d = std::max(d, std::abs(rho_[static_cast<Eigen::Index>(a)] / rho0_ - 1.0));
  return d;
}

double WcsphSolver::kinetic_energy() const {
  double e = 0;
  for (std::size_t a = 0; a < particles_.size(); ++a)
    if (particles_.kind[a] == ParticleKind::fluid && !inactive_[a]) {
      const auto k = static_cast<Eigen::Index>(a);
      e += 0.5 * mass_[k] * (state_.u[k] * state_.u[k] + state_.v[k] * state_.v[k]);
    }
  return e;
}

double WcsphSolver::compression_energy() const {
  double sum = 0, volume = 0, sum_p = 0;
  for (std::size_t a = 0; a < particles_.size(); ++a)
    if (particles_.kind[a] == ParticleKind::fluid && !inactive_[a]) {
      const auto k = static_cast<Eigen::Index>(a);
      const double va = mass_[k] / rho_[k];
      volume += va, sum_p += va * state_.p[k], sum += va * state_.p[k] * state_.p[k];
    }
  if (!(volume > 0)) return 0;
  return (sum - sum_p * sum_p / volume) / (2.0 * rho0_ * c_ * c_);
}

StepResult WcsphSolver::take_step(double max_dt) {
  dt_ = landing_step(dt_nominal_, max_dt);
  return scheme_ == WcsphScheme::classic ? take_step_classic() : take_step_tvf();
}

StepResult WcsphSolver::take_step_classic() {
  StepResult result;
  ActiveSet active = active_particles(particles_, inactive_);
  const ParticleSet& ps = active.particles;
  const std::size_t n = ps.size();
  Eigen::VectorXd u = gather(state_.u, active), v = gather(state_.v, active);
  Eigen::VectorXd rho = gather(rho_, active), m = gather(mass_, active);

  // Rebuild at x^n: neighbour pairs and the dummies' velocity maps.
  auto start = Clock::now();
  const NeighbourPairs pairs = find_neighbour_pairs(ps, options_.kernel.h_over_dx);
  const BoundaryConditions boundary(ps, options_.solver.dummy_velocity, options_.solver.outlet_pressure, kernel_.h());
  times_.neighbours_operators += seconds_since(start);
  pair_count_ = pairs.size();
  interpolated_mirrors_ = boundary.interpolated_mirror_points();
  loss_.near_wall = count_near_wall(ps, pairs, 0.1 * ps.dx);

  // Rates at time n.
  start = Clock::now();
  boundary.apply_velocity(u, v);  // walls: their velocity; dummies: their rule
  Eigen::VectorXd p(static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < n; ++a) {
    const auto e = static_cast<Eigen::Index>(a);
    if (ps.kind[a] == ParticleKind::dummy) continue;
    p[e] = pressure_of(rho[e]);  // Tait
  }
  for (std::size_t a = 0; a < n; ++a) {  // dummies: p_d = p_l, rho_d = Tait^{-1}(p_l) = rho_l
    if (ps.kind[a] != ParticleKind::dummy) continue;
    const auto e = static_cast<Eigen::Index>(a), l = static_cast<Eigen::Index>(ps.link[a]);
    p[e] = p[l];
    rho[e] = rho[l];
  }
  Eigen::VectorXd drho = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
  Eigen::VectorXd ax = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n)), ay = ax;
  const double eta2 = std::pow(options_.kernel.eta_over_h * kernel_.h(), 2);
  const auto& pr = pairs;
  for (std::size_t a = 0; a < n; ++a) {
    const ParticleKind kind = ps.kind[a];
    if (kind != ParticleKind::fluid && kind != ParticleKind::boundary) continue;
    const auto e = static_cast<Eigen::Index>(a);
    const double pa = p[e] / (rho[e] * rho[e]);
    double continuity = 0, diffusion = 0, fx = 0, fy = 0;
    for (std::size_t k = pr.offset[a]; k < pr.offset[a + 1]; ++k) {
      const auto b = static_cast<Eigen::Index>(pr.neighbour[k]);
      const double uab = u[e] - u[b], vab = v[e] - v[b];
      const bool fluid_b = ps.kind[static_cast<std::size_t>(b)] == ParticleKind::fluid;
      if (kind == ParticleKind::fluid || fluid_b)  // wall rows: fluid neighbours only (see the header)
        continuity += m[b] / rho[b] * (uab * pr.gx[k] + vab * pr.gy[k]);  // V_b u_ab . grad_a W_ab
      if (kind != ParticleKind::fluid) continue;
      const double xdotg = pr.rx[k] * pr.gx[k] + pr.ry[k] * pr.gy[k];
      const double r2 = pr.r[k] * pr.r[k];
      // delta-SPH (Molteni & Colagrossi 2009): delta h c sum_b psi_ab . grad_a W_ab V_b,
      // psi_ab = 2 (rho_b - rho_a) x_ba / r_ab^2
      if (delta_ > 0) diffusion -= 2.0 * m[b] / rho[b] * (rho[b] - rho[e]) * xdotg / (r2 + eta2);
      double pressure = m[b] * (pa + p[b] / (rho[b] * rho[b]));  // eq. 16
      if (alpha_ > 0) {  // Monaghan (1992): Pi_ab = -alpha h c mu_ab / rhobar_ab, approaching pairs only
        const double ux = uab * pr.rx[k] + vab * pr.ry[k];
        if (ux < 0) pressure += m[b] * alpha_ * kernel_.h() * c_ * (-ux / (r2 + 0.01 * kernel_.h() * kernel_.h())) /
                                    (0.5 * (rho[e] + rho[b]));
      }
      const double viscous = m[b] * nu_ * (rho[e] + rho[b]) / (rho[e] * rho[b]) * xdotg / (r2 + eta2);
      fx += -pressure * pr.gx[k] + viscous * uab;
      fy += -pressure * pr.gy[k] + viscous * vab;
    }
    drho[e] = rho[e] * continuity + delta_ * kernel_.h() * c_ * diffusion;  // continuity (+ delta-SPH)
    if (kind == ParticleKind::fluid) {
      ax[e] = fx + force_x_;  // momentum
      ay[e] = fy + force_y_;
    }
  }
  times_.predictor += seconds_since(start);

  // Symplectic Euler: u^{n+1} = u^n + dt a^n, rho^{n+1} = rho^n + dt drho^n, x^{n+1} = x^n + dt u^{n+1}.
  start = Clock::now();
  const Eigen::VectorXd fluid = fluid_indicator(ps);
  Eigen::VectorXd u_new = u + dt_ * ax, v_new = v + dt_ * ay;
  boundary.apply_velocity(u_new, v_new);
  rho += dt_ * drho;  // fluid and boundary particles (drho = 0 elsewhere)
  for (std::size_t a = 0; a < n; ++a) {
    const auto e = static_cast<Eigen::Index>(a);
    if (ps.kind[a] == ParticleKind::fluid) {
      const auto b = static_cast<std::size_t>(active.index[a]);
      particles_.x[b] = wrap_periodic(ps, ps.x[a] + dt_ * u_new[e]);
      particles_.y[b] = ps.y[a] + dt_ * v_new[e];
    }
    if (ps.kind[a] != ParticleKind::dummy) p[e] = pressure_of(rho[e]);
  }
  for (std::size_t a = 0; a < n; ++a) {
    if (ps.kind[a] != ParticleKind::dummy) continue;
    const auto e = static_cast<Eigen::Index>(a), l = static_cast<Eigen::Index>(ps.link[a]);
    p[e] = p[l];
    rho[e] = rho[l];
  }
  measure_step(u, v, u_new, v_new, fluid, dt_, l_ref_, u_ref_, result);
  scatter(u_new, active, state_.u);
  scatter(v_new, active, state_.v);
  scatter(p, active, state_.p);
  scatter(rho, active, rho_);
  times_.projection += seconds_since(start);

  end_of_step();  // the wall guard; fluid particles that crossed a wall leave the equations
  return result;
}

void WcsphSolver::evaluate_tvf(double pressure_dt) {
  const ActiveSet active = active_particles(particles_, inactive_);
  const ParticleSet& ps = active.particles;
  const std::size_t n = ps.size();
  const auto en = static_cast<Eigen::Index>(n);
  Eigen::VectorXd u = gather(state_.u, active), v = gather(state_.v, active);
  const Eigen::VectorXd uh = gather(uh_, active), vh = gather(vh_, active), m = gather(mass_, active);
  auto start = Clock::now();
  const NeighbourPairs pairs = find_neighbour_pairs(ps, options_.kernel.h_over_dx);
  if (!boundary_ || boundary_particles_ != n || ++boundary_age_ >= boundary_refresh) {
    boundary_ = std::make_unique<BoundaryConditions>(ps, options_.solver.dummy_velocity, options_.solver.outlet_pressure,
                                                     kernel_.h());
    boundary_age_ = 0;
    boundary_particles_ = n;
  }
  const BoundaryConditions& boundary = *boundary_;
  times_.neighbours_operators += seconds_since(start);
  pair_count_ = pairs.size();
  interpolated_mirrors_ = boundary.interpolated_mirror_points();
  loss_.near_wall = count_near_wall(ps, pairs, 0.1 * ps.dx);

  start = Clock::now();
  const bool edac = scheme_ == WcsphScheme::edac;
  const auto is_fluid = [&](std::size_t a) { return ps.kind[a] == ParticleKind::fluid; };
  Eigen::VectorXd rho(en), p = edac ? gather(state_.p, active) : Eigen::VectorXd(en), V(en);
  // Fluid: summation density rho_a = m_a sum_b W_ab (self included), V_a = m_a / rho_a;
  // tvf: p = p0 (rho/rho0 - 1); edac: p is carried (the EDAC equation below).
  for (std::size_t a = 0; a < n; ++a) {
    if (!is_fluid(a)) continue;
    const auto e = static_cast<Eigen::Index>(a);
    const double h_a = smoothing_length(ps, a, options_.kernel.h_over_dx);
    double sigma = kernel_.value(0.0) * std::pow(kernel_.h() / h_a, 2);
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) sigma += pairs.w[k];
    rho[e] = m[e] * sigma;
    V[e] = 1.0 / sigma;
    if (!edac) p[e] = p0_ * (rho[e] / rho0_ - 1.0);
  }
  // Walls (boundary particles and dummies alike, Adami et al. 2012): the
  // Shepard mean of the fluid's pressure (no body force, walls without
  // acceleration), the volume they were given; their density: tvf the state
  // equation's of that pressure, edac rho0 (as PySPH's EDAC solids).
  const auto wall_pressure = [&] {
    for (std::size_t a = 0; a < n; ++a) {
      if (is_fluid(a)) continue;
      const auto e = static_cast<Eigen::Index>(a);
      double sw = 0, sp = 0;
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
        const auto b = static_cast<std::size_t>(pairs.neighbour[k]);
        if (!is_fluid(b)) continue;
        sw += pairs.w[k], sp += p[static_cast<Eigen::Index>(b)] * pairs.w[k];
      }
      p[e] = sw > 0 ? sp / sw : 0.0;
      rho[e] = edac ? rho0_ : rho0_ * (1.0 + p[e] / p0_);
      V[e] = ps.volume[a];
    }
  };
  wall_pressure();
  const double eps = 0.01 * kernel_.h() * kernel_.h();
  if (edac && pressure_dt > 0) {
    // The EDAC equation (Ramachandran & Puri 2019), over fluid and wall neighbours:
    //   dp_a/dt = rho_a c^2 sum_b V_b u_ab . grad_a W_ab
    //           + 1/m_a sum_b (V_a^2 + V_b^2) eta_ab x_ab . grad_a W_ab / (r^2 + 0.01 h^2) (p_a - p_b),
    // eta_ab = 2 nu_edac rho_a rho_b / (rho_a + rho_b); the walls' u is the wall's own
    // (a dummy's: its boundary particle's), the fluid's the half-step velocity of the kick.
    Eigen::VectorXd p_new = p;
    for (std::size_t a = 0; a < n; ++a) {
      if (!is_fluid(a)) continue;
      const auto e = static_cast<Eigen::Index>(a);
      const double va2 = V[e] * V[e];
      double divergence = 0, diffusion = 0;
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
        const auto b = static_cast<std::size_t>(pairs.neighbour[k]);
        const auto eb = static_cast<Eigen::Index>(b);
        double ux = u[e] - u[eb], uy = v[e] - v[eb];
        if (!is_fluid(b)) {  // a wall: only the normal relative velocity (u_a - u_wall) . n n
          const auto w = static_cast<std::size_t>(ps.kind[b] == ParticleKind::dummy ? ps.link[b] : static_cast<int>(b));
          const auto ew = static_cast<Eigen::Index>(w);
          const double nx = ps.normal_x[w], ny = ps.normal_y[w];
          const double un = (u[e] - u[ew]) * nx + (v[e] - v[ew]) * ny;
          ux = un * nx, uy = un * ny;
        }
        divergence += V[eb] * (ux * pairs.gx[k] + uy * pairs.gy[k]);
        const double eta = 2.0 * nu_edac_ * rho[e] * rho[eb] / (rho[e] + rho[eb]);
        const double xdotg = pairs.rx[k] * pairs.gx[k] + pairs.ry[k] * pairs.gy[k];
        diffusion += (va2 + V[eb] * V[eb]) * eta * xdotg / (pairs.r[k] * pairs.r[k] + eps) * (p[e] - p[eb]);
      }
      p_new[e] = p[e] + pressure_dt * (rho[e] * c_ * c_ * divergence + diffusion / m[e]);
    }
    p = p_new;
    wall_pressure();
  }
  // The walls' velocity: boundary particles (on the wall) hold the wall's,
  // dummies take solver.dummy_velocity's rule (mirror: 2 u_wall - u(x_m), x_m
  // the mirror point through the wall particle), as in eisph. Adami's own
  // rule, 2 u_wall - (Shepard mean of the fluid's u) on every solid particle,
  // puts the no-slip wall between the solid and the fluid particles: with
  // eisph's particles on the wall line it was 15 % off the exact Couette
  // start-up at t = 0.1 s and 3.6 % at t = 3 s (the mirror rule: printout of
  // the test).
  boundary.apply_velocity(u, v);
  // edac: the pressure of the momentum equation less the mean over a's
  // neighbours, self included (Basa, Quinlan & Lastiwka 2009, as PySPH's EDAC
  // scheme): a constant pressure gives no force whatever the disorder.
  Eigen::VectorXd p_mean = Eigen::VectorXd::Zero(en);
  if (edac)
    for (std::size_t a = 0; a < n; ++a) {
      if (!is_fluid(a)) continue;
      const auto e = static_cast<Eigen::Index>(a);
      double sum = p[e];
      for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) sum += p[static_cast<Eigen::Index>(pairs.neighbour[k])];
      p_mean[e] = sum / static_cast<double>(pairs.offset[a + 1] - pairs.offset[a] + 1);
    }
  // Fluid accelerations (Adami, Hu & Adams 2013, eq. 8), over fluid and wall neighbours.
  Eigen::VectorXd ax = Eigen::VectorXd::Zero(en), ay = ax, bx = ax, by = ax;
  for (std::size_t a = 0; a < n; ++a) {
    if (!is_fluid(a)) continue;
    const auto e = static_cast<Eigen::Index>(a);
    const double va2 = V[e] * V[e], eta_a = nu_ * rho[e];
    const double axx = rho[e] * u[e] * (uh[e] - u[e]), axy = rho[e] * u[e] * (vh[e] - v[e]);
    const double ayx = rho[e] * v[e] * (uh[e] - u[e]), ayy = rho[e] * v[e] * (vh[e] - v[e]);
    const double pa = p[e] - p_mean[e];
    double fx = 0, fy = 0, gx = 0, gy = 0;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const auto b = static_cast<std::size_t>(pairs.neighbour[k]);
      const auto eb = static_cast<Eigen::Index>(b);
      const double f = (va2 + V[eb] * V[eb]) / m[e];
      const double pbar = (rho[eb] * pa + rho[e] * (p[eb] - p_mean[e])) / (rho[e] + rho[eb]);
      fx -= f * pbar * pairs.gx[k], fy -= f * pbar * pairs.gy[k];  // pressure gradient
      gx -= f * pb_ * pairs.gx[k], gy -= f * pb_ * pairs.gy[k];    // background pressure
      const double eta_b = nu_ * rho[eb], eta = 2.0 * eta_a * eta_b / (eta_a + eta_b);
      const double xdotg = pairs.rx[k] * pairs.gx[k] + pairs.ry[k] * pairs.gy[k];
      const double visc = f * eta * xdotg / (pairs.r[k] * pairs.r[k] + eps);
      fx += visc * (u[e] - u[eb]), fy += visc * (v[e] - v[eb]);  // viscosity (walls: the ghost velocity)
      if (!is_fluid(b)) continue;
      // Artificial stress A = rho u (u_transport - u), between fluid particles.
      const double bxx = rho[eb] * u[eb] * (uh[eb] - u[eb]), bxy = rho[eb] * u[eb] * (vh[eb] - v[eb]);
      const double byx = rho[eb] * v[eb] * (uh[eb] - u[eb]), byy = rho[eb] * v[eb] * (vh[eb] - v[eb]);
      fx += f * 0.5 * ((axx + bxx) * pairs.gx[k] + (axy + bxy) * pairs.gy[k]);
      fy += f * 0.5 * ((ayx + byx) * pairs.gx[k] + (ayy + byy) * pairs.gy[k]);
    }
    ax[e] = fx + force_x_, ay[e] = fy + force_y_, bx[e] = gx, by[e] = gy;
  }
  scatter(ax, active, ax_);
  scatter(ay, active, ay_);
  scatter(bx, active, bx_);
  scatter(by, active, by_);
  scatter(rho, active, rho_);
  scatter(p, active, state_.p);
  scatter(u, active, state_.u);  // fluid unchanged; walls and dummies as above
  scatter(v, active, state_.v);
  times_.predictor += seconds_since(start);
}

// Kick-drift-kick (velocity Verlet), one evaluation a step, as PySPH's
// TransportVelocityStep: u^{n+1/2} = u^n + dt/2 a^n, u~ = u^{n+1/2} + dt/2 b^n,
// x^{n+1} = x^n + dt u~; rates at x^{n+1}; u^{n+1} = u^{n+1/2} + dt/2 a^{n+1}.
// edac: the rates at x^{n+1} first advance p^{n+1} = p^n + dt (dp/dt)(u^{n+1/2}, p^n),
// then a^{n+1} takes p^{n+1} (Stoermer-Verlet for the acoustic pair u, p).
StepResult WcsphSolver::take_step_tvf() {
  StepResult result;
  if (!have_rates_) {
    evaluate_tvf(0.0);
    have_rates_ = true;
  }
  const Eigen::VectorXd u_old = state_.u, v_old = state_.v;
  const auto fluid_active = [&](std::size_t a) { return particles_.kind[a] == ParticleKind::fluid && !inactive_[a]; };
  const double half = 0.5 * dt_;
  for (std::size_t a = 0; a < particles_.size(); ++a) {
    if (!fluid_active(a)) continue;
    const auto e = static_cast<Eigen::Index>(a);
    state_.u[e] += half * ax_[e];
    state_.v[e] += half * ay_[e];
    uh_[e] = state_.u[e] + half * bx_[e];
    vh_[e] = state_.v[e] + half * by_[e];
    particles_.x[a] = wrap_periodic(particles_, particles_.x[a] + dt_ * uh_[e]);
    particles_.y[a] += dt_ * vh_[e];
  }
  loss_.pushed_off_wall += wall_guard_.apply(particles_, inactive_, state_.u, state_.v);
  take_out_lost_particles(particles_, in_domain_, inactive_, state_, loss_);
  evaluate_tvf(dt_);
  Eigen::VectorXd moved = Eigen::VectorXd::Zero(state_.u.size());  // 1 on the active fluid particles
  for (std::size_t a = 0; a < particles_.size(); ++a) {
    if (!fluid_active(a)) continue;
    const auto e = static_cast<Eigen::Index>(a);
    state_.u[e] += half * ax_[e];
    state_.v[e] += half * ay_[e];
    moved[e] = 1.0;
  }
  measure_step(u_old, v_old, state_.u, state_.v, moved, dt_, l_ref_, u_ref_, result);
  state_.time += dt_;
  ++state_.step;
  return result;
}

}  // namespace eisph
