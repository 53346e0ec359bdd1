// Lagrangian ISPH: the projection method of Cummins & Rudman (1999) on
// particles that move with the flow, as Lee et al. (2008) compare it with
// WCSPH. Walls, their dummies, inlets and outlets stay put; fluid particles
// move. The same kernel, operators (D eq. 17, G of solver.pressure_gradient,
// L eqs. 19/20), wall and dummy rules as EisphSolver, rebuilt every step
// because the fluid particles have moved.
//
// One step, from x^n, u^n (fluid particles a):
//   0. positions advanced   x*_a = x^n_a + dt u^n_a                  (C&R 1999, the half-step they move to)
//   1. rebuild at x*:       neighbour pairs, D, G, L, the boundary maps (dummy
//                           mirror points now fall between fluid particles: MLS),
//                           the pressure matrix A = S L P and its factorisation
//   2. predictor            u* = u^n + dt (nu L u^n + F)             (no convective term: Lagrangian)
//                           (stabilised: - dt/rho G p^n, p^n as the particles carry it)
//   3. Poisson              A p^{n+1} = rho/dt S D u* - S L p_fixed  (lap p = rho/dt div u*) on fluid rows;
//                           L p = 0 on wall rows (a homogeneous Neumann-like wall condition, as
//                           C&R impose dp/dn = 0 at walls; the paper's wall rows rho/dt D u* = 0
//                           are inconsistent at the lid corners and kicked the corner particle
//                           to 0.39 U in the first step of the 20 x 20 cavity, against 0.065 U)
//                           (stabilised: for the increment q = p^{n+1} - p^n, below)
//   4. projection           u^{n+1} = u* - dt/rho G p^{n+1}           (stabilised: G q)
//   5. positions updated    x^{n+1}_a = x^n_a + dt (u^n_a + u^{n+1}_a)/2   (trapezoidal, C&R 1999 / Lee et al. 2008)
//   5b. particle shifting   with the pairs at x* (moving_particles.hpp), dt_s = dt / C_t
//                           (see "Small steps" below): by default
//                           Fickian (Lind et al. 2012; solver.fickian_shifting = A = 4),
//                             dr_a = -A h |u_a| dt_s sum_b V_b grad_a W_ab;
//                           with A = 0, Xu, Stansby & Laurence (2009) (solver.particle_shifting
//                           = C, default 0.04, 0: off),
//                             dr_a = C U_max dt_s sum_b (rbar_a / r_ab)^2 x_ab / r_ab,
//                           rbar_a the mean distance to a's neighbours (all kinds:
//                           walls and dummies push too); then u_a += dr_a . grad u_a
//                           (the difference gradient at x*, Xu et al.'s Taylor correction)
//   6. fluid particles outside the fluid region are taken out (moving_particles.hpp).
//
// Why the shifting (measured, 20 x 20 cavity, Re = 100; wall guard as fixed
// in wall_guard.hpp): without it the run blew up at t ~ 1-2 s whatever the
// time step (C_t = 0.2: step 277, t = 1.33; C_t = 1: step 90, t = 2.2; the
// symmetric G: step 213, t = 1.02): the particles, advected exactly along
// the streamlines of a divergence-free field, bunch up in lines and open voids
// (Xu et al. 2009's observation for the same cavity), the SPH operators lose
// consistency there and the approximate projection (L != D G) amplifies it.
// With C = 0.04: C_t = 0.2 and C_t = 1 both to t = 10 s, no particle lost,
// centreline velocities within 0.015 U of EISPH's at t = 10 (C_t = 1) and
// 0.035 U at t = 2 (C_t = 0.2) (tests/test_lagrangian.cpp); the wall guard
// acted 4673 times in 2083 steps at C_t = 0.2, never at C_t = 1.
// The 60 x 60 cavity at Re = 1000, C_t = 1, lid corners at rest (the case
// file's), with Xu's law: from t ~ 0.3 s particles next to the top-left
// corner, sucked into it by its low pressure, move into the side wall at
// ~0.7 U and bunch (0.35 dx apart); a velocity spike (2-5 U) throws them out
// through the lid, 1.6-2.5 dx above it, beyond the wall guard's reach (2
// spacings); blown up at t = 1.36 s. Not cured by C_t = 0.5, the copy dummy
// rule, C = 0.1 (397 lost by t = 0.32 s), a shift capped at 0.05-0.1 dx, a
// wall guard that reflects instead of placing at c s (1,330 lost by 0.85 s);
// lid_corners "half" and "lid" reached t = 29.3 and 35.8 s. The Fickian law
// (solver.fickian_shifting = 4, the default since): to t = 72 s, none lost,
// 155,649 wall-guard pushes in 9,000 steps; l2 of p against the FV solution
// 0.845 against EISPH's 0.107 (README). On the 20 x 20 cavity it also keeps
// every particle (tests/test_lagrangian.cpp).
// Small steps (issue 14; 60 x 60, Re = 1000, resting lid corners, Fickian
// A = 4 with D = A h |u| dt as before): C_t = 1 ran to t = 72 s, but the
// case file's C_t = 0.2 diverged at step 220 (t = 0.35 s, 37 U). Measured
// on the way (snapshots every 0.05 s): everything happens at the upstream
// lid corner (0, 1): max |u| 0.35, 0.67, 1.04, 1.37, 1.94, 2.37 U at t =
// 0.05 ... 0.30 s, all within 0.05 of that corner, the smallest particle
// distance falling to 0.40, 0.19, 0.08 dx by t = 0.15, 0.2, 0.25 s; the wall
// guard pushed 227 particles in 219 steps (about one a step; 6 in the last
// 30 steps before the blow-up, none in the last 10), so it is not the cause. The approximate
// projection u <- u* - G L^-1 D u* is not idempotent (L != D G): what it
// leaves, D u^{n+1} != 0, is projected again at the next step, so its error
// comes per step, not per unit time, and five times as many steps at C_t =
// 0.2 bring five times as much disorder per second; while the Fickian shift
// A h |u| dt (Skillen et al. 2013's coefficient) shrinks with dt. With
// A = 20 = 4 / 0.2 (the C_t = 1 shift per step) C_t = 0.2 ran to t = 1.5 s,
// none lost, 2 pushes a step. So the shift now uses dt / C_t in place of dt
// (the eq. 22 step at C_t = 1, the same per step for every C_t; as in Lind
// et al. 2012, whose diffusion coefficient is a fixed multiple of h^2 per
// step, cited from memory), for both laws; C_t = 1 runs are unchanged.
// The position update (steps 0 and 5) is the predictor-corrector of
// Cummins & Rudman's algorithm as Lee et al. (2008) use it, cited from memory:
// to be checked against the papers' text, which was not at hand.
// The projection (solver.lisph_projection; solver.projection is eisph's):
// "nonincremental", steps 2-4 as above at every dt, or "stabilised" (the
// default), eisph's stabilised increment (eisph_solver.cpp,
// add_stabilised_source) on the moving particles, p^n the pressure each
// particle carries and Q = L - D~G built at x*:
//   fluid rows  A q = omega [ rho/dt D u* - tau/dt Q p^n ],   wall rows  A q = -omega L p^n,
//   tau = max(dt, tau_0), omega = dt / tau, tau_0 = solver.lisph_stabilisation x min(0.4 h/U,
//   0.125 h^2/nu) (default 0.2).
// With tau = dt this is the nonincremental scheme exactly: L (p^n + q) =
// rho/dt D u*_0 (u*_0 the predictor without G p^n) and u^{n+1} = u*_0 - dt/rho
// G p^{n+1}. So it is the paper's pressure whenever dt >= tau_0 (C_t >= 0.2),
// and below that its divergence residual D u = tau/rho Q p keeps the time
// tau_0 instead of shrinking with dt. Why (issue 14; 60 x 60, Re = 1000,
// resting lid corners, to t = 2 s): the nonincremental scheme is this one
// with tau = dt, and it diverged at C_t = 0.1 (t = 0.43 s, above); with
// tau = t_ref (10 dt) it reached t = 1.14 s; with tau = 0.2 t_ref (2 dt, omega
// 0.5) it ran to t = 2 s, none lost, 2,760 wall-guard pushes in 2,500 steps.
// A fixed tau = 0.2 t_ref at C_t = 1 (tau = 0.2 dt) diverged at t = 0.86 s,
// hence the floor rather than a fixed tau. README has the table.
// The operators at x* serve the whole step; x^{n+1} differs from x* by
// dt (u^{n+1} - u^n)/2 = O(dt^2), and the next step rebuilds anyway.
#pragma once

#include "linalg/krylov_pressure_solver.hpp"
#include "solver/lagrangian_solver.hpp"

namespace eisph {

class LisphSolver final : public LagrangianSolver {
 public:
  LisphSolver(const FlowOptions& options, ParticleSet particles, DomainTest in_domain);


  SolverMethod method() const override { return SolverMethod::lisph; }
  double poisson_setup_seconds() const { return poisson_setup_seconds_; }
  std::size_t pressure_unknowns() const { return unknowns_; }
  bool pressure_singular() const { return singular_; }
  MethodDescription describe() const override;   // solver/method_reports.cpp
  MethodRecord record(double steps) const override;
  // max over fluid particles of |D u^{n+1}| L_ref / U_ref after the last
  // projection (D at the step's x*).
  double max_divergence() const { return max_divergence_; }
  double rms_divergence() const { return rms_divergence_; }  // the same, root mean square over fluid particles
  std::size_t preconditioner_builds() const { return krylov_.preconditioner_builds(); }

 protected:
  StepResult take_step(double max_dt) override;

 private:
  double rho_, tau_;  // tau: the stabilised projection's time
  Eigen::VectorXd increment_;  // stabilised: the last step's q = p^{n+1} - p^n on the unknowns (the next guess)
  double poisson_setup_seconds_ = 0, max_divergence_ = 0, rms_divergence_ = 0;
  std::size_t unknowns_ = 0;
  bool singular_ = false;
  KrylovPressureSolver krylov_;  // lisph_pressure_solver = bicgstab: kept from step to step (warm starts, preconditioner)
};

}  // namespace eisph
