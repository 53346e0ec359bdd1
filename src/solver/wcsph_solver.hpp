// Weakly compressible SPH on moving particles, the method the paper (and Lee
// et al. 2008) compare ISPH with. Three formulations (solver.wcsph_scheme):
//
// "tvf" (default): the transport-velocity formulation of Adami, Hu & Adams
// (2013), with the wall pressure of Adami, Hu & Adams (2012), the scheme of
// PySPH's TVF (read, not copied):
//   density          rho_a = m_a sum_b W_ab (self included; fluid and wall neighbours),
//                    m_a = rho0 / (that sum at t = 0), V_a = m_a / rho_a
//   state            p = p0 (rho/rho0 - 1), p0 = rho0 c^2
//   momentum         du_a/dt = 1/m_a sum_b (V_a^2 + V_b^2) [ -pbar_ab grad_a W_ab
//                      + eta_ab x_ab.grad_a W_ab /(r^2 + 0.01 h^2) u_ab
//                      + 1/2 (A_a + A_b) . grad_a W_ab ] + F,
//                    pbar_ab = (rho_b p_a + rho_a p_b)/(rho_a + rho_b), eta = 2 eta_a eta_b/(eta_a + eta_b),
//                    A = rho u (u~ - u) (fluid neighbours only)
//   transport        du~/dt = du/dt - pb/m_a sum_b (V_a^2 + V_b^2) grad_a W_ab, pb =
//                    solver.background_pressure x p0; particles move with u~
//   walls            boundary particles and dummies: p = Shepard mean of the fluid's p
//                    (Adami 2012, no body force), rho from p, their own volume; velocity:
//                    boundary particles the wall's, dummies solver.dummy_velocity's rule
//                    (mirror: second order, as eisph; rebuilt every 5 steps). Adami's
//                    2 u_wall - (Shepard mean) on every solid particle put the no-slip
//                    wall half a spacing into the fluid with eisph's particles on the wall
//                    line: 15 % off the exact Couette start-up at t = 0.1 s (mirror: 0.5 %)
//   integrator       kick-drift-kick, one evaluation a step (TransportVelocityStep)
//   time step        as below, C_t = 0.5 (wcsph_default_courant)
// The background pressure keeps the particles evenly spread, which is what
// the classic scheme lacked (below). The pressure output is p = p0 (rho/rho0 - 1):
// the acoustic start-up waves show in it.
//
// "edac": the same transport-velocity formulation with the pressure of the
// entropically damped artificial compressibility (EDAC) equation of
// Ramachandran & Puri (2019), as PySPH's EDACScheme for internal flows (pb > 0;
// read, not copied), in place of the state equation:
//   pressure         dp_a/dt = rho_a c^2 sum_b V_b u_ab . grad_a W_ab
//                      + 1/m_a sum_b (V_a^2 + V_b^2) eta_ab x_ab.grad_a W_ab /(r^2 + 0.01 h^2) (p_a - p_b),
//                    eta_ab = 2 nu_e rho_a rho_b/(rho_a + rho_b), nu_e = alpha h c / 8,
//                    alpha = solver.edac_alpha (default 0.5, PySPH's); over fluid and wall
//                    neighbours, a wall's u_ab the normal part ((u_a - u_wall) . n) n of the
//                    relative velocity (n, u_wall: of the wall particle or a dummy's)
//   momentum         as tvf with p - pavg_a for p, pavg_a the mean of p over a's neighbours,
//                    self included (Basa, Quinlan & Lastiwka 2009, PySPH's bql): a uniform
//                    pressure gives no force, so the level p carries (it drifts in a closed
//                    box) does not matter
//   density          summation as tvf, for the volumes only; walls rho0
//   integrator       kick-drift-kick; the evaluation at x^{n+1} first advances
//                    p^{n+1} = p^n + dt (dp/dt)(x^{n+1}, u^{n+1/2}, p^n) and then takes
//                    a^{n+1} with p^{n+1}: Stoermer-Verlet for the acoustic pair (u, p),
//                    one evaluation a step (PySPH's EDACTVFStep is a predictor-corrector
//                    with two)
// What it changes: in linear acoustics the pressure diffusion damps a mode of
// wave number k, with the viscosity's nu k^2 on the velocity, at the energy rate
// (nu + nu_e) k^2, which tvf's state equation lacks; there p follows the
// summation density, whose particle-to-particle noise (0.1 % of rho0 is
// 0.1 rho0 U^2 at c = 10 U) is the pressure noise. Measured (README, Issue 14,
// measured): the interior pressure is smooth, but the cavity's gravest acoustic
// modes are not brought down (0.05-0.1 rho0 U^2 at Re = 100, 60 x 60), and a
// standing wave between two walls decays faster than that rate, not at it.
// The full relative velocity of a wall (PySPH's) made the cavity's upstream
// lid corner, where the lid moves away from the resting side wall, a source of
// -rho c^2 div u that EDAC integrates without bound: on the 20 x 20 cavity at
// Re = 100 the pressure there fell to -25 rho U^2 by t = 1 s, five fluid
// particles collapsed onto one point in the corner (the quartic's grad W(0) = 0
// never separates them) and the run blew up at t = 4.3 s; with the normal part
// only it runs (README).
//
// "classic": the scheme below, which blows up on the 60 x 60 cavity. Fluid particles carry a density rho_a and a
// fixed mass m_a = rho0 V_a (V_a: the initial volume); their volume is
// V_a = m_a / rho_a. Walls, dummies, inlets and outlets stay put.
//
//   equation of state (Tait)  p_a = B ((rho_a/rho0)^7 - 1),  B = rho0 c^2 / 7,  c = solver.sound_speed
//   continuity                d rho_a/dt = rho_a sum_b V_b (u_a - u_b) . grad_a W_ab
//   momentum                  d u_a/dt = - sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab      (eq. 16)
//                                        + sum_b m_b (mu_a + mu_b)/(rho_a rho_b) x_ab.grad_a W_ab/(r_ab^2 + eta^2) u_ab
//                                        + F                                     (Morris et al. 1997, mu = rho nu)
//   walls                     boundary particles: the wall velocity, density from continuity
//                             summed over their fluid neighbours only (the rigid wall's own
//                             particles and dummies slide along one another, at the lid
//                             corners for ever, and must not compress the wall: with them the
//                             corner pressure grew without bound, 800 rho U^2 by t = 0.06 on the
//                             20 x 20 cavity), pressure from Tait; dummies: velocity by solver.dummy_velocity,
//                             the pressure of their boundary particle and the density that
//                             gives it by the inverse Tait law (i.e. the same density)
//   delta-SPH                 d rho_a/dt += delta h c sum_b psi_ab . grad_a W_ab V_b,
//                             psi_ab = 2 (rho_b - rho_a) x_ba / (r_ab^2 + eta^2)
//                             (Molteni & Colagrossi 2009; solver.delta_sph = delta,
//                             default 0.1, 0: off), over all neighbours (dummies
//                             carry their wall particle's density)
//   artificial viscosity      Monaghan (1992) (solver.artificial_viscosity = alpha,
//                             default 0.05, 0: off): Pi_ab = -alpha h c mu_ab / rhobar_ab,
//                             mu_ab = u_ab . x_ab / (r_ab^2 + 0.01 h^2) for approaching
//                             pairs, added to the pressure term of eq. 16
//
// Why (measured, 20 x 20 cavity, Re = 100, C_t = 0.5): without delta-SPH
// the density field carried high-frequency noise from the impulsive start
// and the lid corners that nothing damped (the Morris viscosity acts on u
// only); |rho/rho0 - 1| grew to 1.25 and the run blew up at step 686 (t =
// 0.75 s; t = 1.18 s at C_t = 0.25, whatever the step). delta = 0.1 alone:
// no particle lost to t = 9.5 s, |rho/rho0 - 1| ~ 0.07 to t = 6.5 s, but
// from t ~ 7 s the particle noise grew again (|rho/rho0 - 1| 0.31 at t = 9.3,
// the wall guard acting 30682 times by t = 9.5, 16 per step at the end).
// With alpha = 0.05 as well: t = 9.996 s (9163 steps; the run was stopped
// by its wall-clock limit 4 ms of simulated time short of 10 s), none lost,
// |rho/rho0 - 1| <= 0.1 throughout, 13307 wall-guard pushes (1.4 per step,
// not growing); alpha = 0.1 about the same (12232 pushes by t = 9.9). The
// centreline velocities are within 0.15 U of EISPH's at t = 1.5 s
// (tests/test_lagrangian.cpp).
//
// Integrator: symplectic (semi-implicit) Euler, one rebuild of the neighbour
// pairs per step, at x^n:
//   u^{n+1} = u^n + dt (du/dt)^n,  rho^{n+1} = rho^n + dt (d rho/dt)^n,  x^{n+1} = x^n + dt u^{n+1}
// Symplectic for the conservative (pressure) part, so the acoustic energy
// does not grow for dt within the acoustic CFL limit; first order in time,
// which is below the spatial error at these dt (dt ~ h/c).
//
// Time step: dt = C_t min(0.4 h/(c + U_ref), 0.125 h^2/nu) (time_step.hpp).
// C_t = 0.5 by default (wcsph_default_courant), measured on the 20 x 20
// cavity at Re = 100 with c = 10 U: C_t = 1 blew up by t = 0.4 (max speed
// 390 U); 0.5 and 0.25 both ran on and lost their first particle (through the
// lid near its right corner) at the same simulated time t = 0.13, so at 0.5
// the losses are not a time-step effect and the step is twice 0.25's.
// Fluid particles outside the fluid region are taken out as in lisph.
//
// Not stable on the 60 x 60 cavity (measured; cause not found). Re = 1000
// (cases/cavity/re1000_n60.toml), C_t = 0.5: blew up at t = 0.62 s with the
// lid corners at rest, 0.45 s with lid_corners = "half" (at the top-right
// corner: particles 0.2 dx apart, p ~ 3000 rho U^2); C_t = 1: 0.24 s. Tried
// with "half", C_t = 0.5, none curing it (blow-up time): particle shifting
// C = 0.04 as in lisph (2.26 s, in the interior at (0.16, 0.87)) and, each
// with that shifting: alpha = 0.2 (0.48 s), c = 20 U (1.0 s), a background
// pressure of 1 or 5 rho U^2 in the momentum equation (1.58, 2.65 s), the
// walls' pressure as the kernel-weighted mean of their fluid neighbours'
// (Adami et al. 2012; 2.48 s, and 0.45 s without shifting), and that with a
// wall guard reflecting particles in the clearance line (2.54 s). Re = 100
// (re100_n60.toml): 1.46 s at the file's C_t = 0.2, 0.85 s at 0.5, 2.26 s
// with the reflecting guard alone; with the Adami wall pressure 0.33 s, and
// with it a background pressure of 2 or 10 rho U^2 in the momentum equation
// 0.49 s and 1.09 s (the wall guard then pushing 17 particles a step). None
// of these is kept: on the 20 x 20 cavity shifting raised max |rho/rho0 - 1|
// from 0.18 to 0.28 and the reflecting guard to 0.38, and none stabilised the
// 60 x 60 runs.
// What grows first (re100_n60, snapshots every 0.1 s): the pressure of the
// lid's own particles next to the downstream corner, x = 54-58 dx, from
// continuity over their fluid neighbours: 37, 142, 325, 755, 1099 and
// 10054 rho U^2 at t = 0.1, 0.3, 0.7, 0.9, 1.3 and 1.46 s, while the fluid's
// stays below 10 until the blow-up; the wall guard meanwhile pushes about 1.7
// particles a step (17,520 in 10,063 steps). A fixed particle given the lid's
// velocity has no mass flux to balance its continuity sum, so its density
// drifts; but a wall density that cannot drift (Adami's), with or without a
// background pressure, failed sooner. Not tried: Adami's full wall rule
// (the wall's acceleration term, extrapolated dummy velocities), the
// transport-velocity formulation, a kernel whose gradient does not vanish at
// r = 0 (the wall guard makes coincident pairs, which the quartic's
// grad W(0) = 0 never separates).
#pragma once

#include <memory>

#include "solver/lagrangian_solver.hpp"

namespace eisph {

class BoundaryConditions;

class WcsphSolver final : public LagrangianSolver {
 public:
  WcsphSolver(const FlowOptions& options, ParticleSet particles, DomainTest in_domain);
  ~WcsphSolver() override;


  SolverMethod method() const override { return SolverMethod::wcsph; }
  void set_state(FlowState state) override;  // rho from p by the inverse Tait law
  double poisson_setup_seconds() const { return 0; }
  std::size_t pressure_unknowns() const { return 0; }
  bool pressure_singular() const { return false; }
  double max_density_deviation() const;  // max_a |rho_a / rho0 - 1| over fluid particles
  double kinetic_energy() const;         // sum_a m_a |u_a|^2 / 2 over the active fluid particles (per unit depth)
  // sum_a V_a (p_a - <p>)^2 / (2 rho0 c^2), <p> the volume mean, over the same:
  // the acoustic (compression) energy, with the flow's own pressure field in it.
  double compression_energy() const;
  MethodDescription describe() const override;   // solver/method_reports.cpp
  MethodRecord record(double steps) const override;
  double sound_speed() const { return c_; }
  const Eigen::VectorXd& density() const { return rho_; }

  // Tait equation and its inverse.
  double pressure_of(double rho) const;
  double density_of(double p) const;

 protected:
  StepResult take_step(double max_dt) override;

 private:
  StepResult take_step_classic();
  StepResult take_step_tvf();
  // tvf: the accelerations (ax_, ay_: physical; bx_, by_: the background
  // pressure's) at the current positions, with the velocity in state_ and
  // the transport velocity uh_, vh_; sets rho_, state_.p and the walls' values.
  // edac: first advances the carried pressure by pressure_dt (0: the first evaluation, none).
  void evaluate_tvf(double pressure_dt);

  double rho0_, delta_, alpha_, c_ = 0, tait_b_ = 0;
  WcsphScheme scheme_;
  double p0_ = 0, pb_ = 0;  // tvf: p = p0 (rho/rho0 - 1), background pressure pb (tvf, edac)
  double nu_edac_ = 0;      // edac: the pressure diffusivity alpha h c / 8
  Eigen::VectorXd mass_, rho_;  // m_a = rho0 V_a (tvf: rho0 / sum_b W_ab at t = 0), rho_a (all particles)
  Eigen::VectorXd ax_, ay_, bx_, by_, uh_, vh_;  // tvf, all particles
  bool have_rates_ = false;
  // tvf: the dummies' velocity rule, rebuilt every boundary_refresh steps
  // (particles move < 0.03 dx a step at C_t = 0.5, c = 10 U) or when a particle is taken out.
  static constexpr int boundary_refresh = 5;
  std::unique_ptr<BoundaryConditions> boundary_;
  int boundary_age_ = 0;
  std::size_t boundary_particles_ = 0;
};

}  // namespace eisph
