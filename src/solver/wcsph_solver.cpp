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

WcsphSolver::WcsphSolver(const CaseConfig& config, DomainTest in_domain)
    : LagrangianSolver(config, std::move(in_domain), "WcsphSolver"),
      rho0_(config.fluid.rho),
      delta_(config.solver.delta_sph),
      alpha_(config.solver.artificial_viscosity) {
  c_ = config.solver.sound_speed > 0 ? config.solver.sound_speed : 10 * u_ref_;  // 0: not read from a file
  tait_b_ = rho0_ * c_ * c_ / tait_gamma;
  dt_nominal_ = dt_ = wcsph_time_step(config.time.courant, kernel_.h(), c_, u_ref_, nu_);
  const auto n = static_cast<Eigen::Index>(particles_.size());
  mass_ = rho0_ * Eigen::Map<const Eigen::VectorXd>(particles_.volume.data(), n);
  rho_ = Eigen::VectorXd::Constant(n, rho0_);
  finish_setup();
}

double WcsphSolver::pressure_of(double rho) const { return tait_b_ * (std::pow(rho / rho0_, tait_gamma) - 1.0); }
double WcsphSolver::density_of(double p) const { return rho0_ * std::pow(1.0 + p / tait_b_, 1.0 / tait_gamma); }

void WcsphSolver::set_state(FlowState state) {
  LagrangianSolver::set_state(std::move(state));
  for (Eigen::Index a = 0; a < rho_.size(); ++a) rho_[a] = density_of(state_.p[a]);
}

double WcsphSolver::max_density_deviation() const {
  double d = 0;
  for (std::size_t a = 0; a < particles_.size(); ++a)
    if (particles_.kind[a] == ParticleKind::fluid && !inactive_[a])
      d = std::max(d, std::abs(rho_[static_cast<Eigen::Index>(a)] / rho0_ - 1.0));
  return d;
}

StepResult WcsphSolver::take_step(double max_dt) {
  dt_ = landing_step(dt_nominal_, max_dt);
  StepResult result;
  ActiveSet active = active_particles(particles_, inactive_);
  const ParticleSet& ps = active.particles;
  const std::size_t n = ps.size();
  Eigen::VectorXd u = gather(state_.u, active), v = gather(state_.v, active);
  Eigen::VectorXd rho = gather(rho_, active), m = gather(mass_, active);

  // Rebuild at x^n: neighbour pairs and the dummies' velocity maps.
  auto start = Clock::now();
  const NeighbourPairs pairs = find_neighbour_pairs(ps, config_.kernel.h_over_dx);
  const BoundaryConditions boundary(ps, config_.solver.dummy_velocity, config_.solver.outlet_pressure, kernel_.h());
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
  const double eta2 = std::pow(config_.kernel.eta_over_h * kernel_.h(), 2);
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
  const Eigen::ArrayXd change = ((u_new - u).array().square() + (v_new - v).array().square()).sqrt() * fluid.array();
  result.steady_residual = change.maxCoeff() * l_ref_ / (dt_ * u_ref_ * u_ref_);
  result.max_speed = ((u_new.array().square() + v_new.array().square()).sqrt() * fluid.array()).maxCoeff();
  scatter(u_new, active, state_.u);
  scatter(v_new, active, state_.v);
  scatter(p, active, state_.p);
  scatter(rho, active, rho_);
  times_.projection += seconds_since(start);

  end_of_step();  // the wall guard; fluid particles that crossed a wall leave the equations
  return result;
}

}  // namespace eisph
