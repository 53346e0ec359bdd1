// The interface every flow solver of solver.method offers the run loop
// (app/run_case.cpp), and the factory that makes the configured one:
//   eisph  EisphSolver   (solver/eisph_solver.hpp)  particles fixed
//   lisph  LisphSolver   (solver/lisph_solver.hpp)  particles moving, projection
//   wcsph  WcsphSolver   (solver/wcsph_solver.hpp)  particles moving, Tait equation
// The Lagrangian solvers change particles().x, y every step, and take a fluid
// particle that leaves the fluid region (a wall crossed) out of the equations:
// it stays in particles() at the place it was found, with u = v = p = 0, and
// inactive() marks it.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "case/case_config.hpp"
#include "kernel/quartic_kernel.hpp"
#include "linalg/poisson_solver.hpp"
#include "solver/implicit_momentum.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

// The flow at one time level, over all particles.
struct FlowState {
  Eigen::VectorXd u, v, p;
  double time = 0;
  long step = 0;
};

struct StepResult {
  // Transient: max_a |u^{n+1} - u^n| L_ref / (dt U_ref^2) over fluid and
  // outlet particles. Steady mode (eisph): the residual of the steady
  // equations (solver/eisph_solver.hpp), in the same units.
  double steady_residual = 0;
  double max_speed = 0;        // max |u| over fluid and outlet particles
  PoissonSolveStats poisson;
  MomentumSolveStats momentum;  // semi-implicit momentum: both components' solves
  double dt = 0;                // the step taken
};

// Wall-clock seconds spent in each fractional step, summed over the run.
// The Lagrangian methods add the per-step rebuild: neighbour pairs, operators
// and boundary maps (neighbours_operators) and the pressure matrix with its
// factorisation (factorisation); wcsph puts its rate sums in predictor.
struct PhaseTimes {
  double predictor = 0, poisson_rhs = 0, poisson_solve = 0, projection = 0;
  double neighbours_operators = 0, factorisation = 0;
  double total() const {
    return predictor + poisson_rhs + poisson_solve + projection + neighbours_operators + factorisation;
  }
};

// Particle losses of a Lagrangian run (zero for eisph).
struct ParticleLoss {
  std::size_t crossed_wall = 0;  // fluid particles found outside the fluid region (taken out)
  std::size_t near_wall = 0;     // fluid particles closer than 0.1 dx to a wall particle, at the last step
  std::size_t pushed_off_wall = 0;  // corrections of the wall guard (solver/wall_guard.hpp), summed over the run
  // Fluid particles taken out because no other particle was within their
  // support (alone in a void; lisph: a zero row and column of the pressure matrix).
  std::size_t isolated = 0;
  // Where and when the last lost particle was found (NaN while none is lost).
  double last_lost_x = std::numeric_limits<double>::quiet_NaN(), last_lost_y = last_lost_x, last_lost_time = last_lost_x;
};

// Wall-clock seconds since `start` (the solvers' phase timers).
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Whether (x, y) is in the fluid region (on its boundary counts as inside).
using DomainTest = std::function<bool(double, double)>;

class FlowSolver {
 public:
  virtual ~FlowSolver() = default;

  // Advances the flow by one time step, of at most max_dt (the run loop
  // passes the time left to the next output time, so that the step lands on it).
  StepResult step(double max_dt = std::numeric_limits<double>::infinity()) { return take_step(max_dt); }

  virtual SolverMethod method() const = 0;
  virtual bool particles_move() const { return false; }
  virtual const ParticleSet& particles() const = 0;
  virtual const QuarticKernel& kernel() const = 0;
  virtual const FlowState& state() const = 0;
  virtual void set_state(FlowState state) = 0;
  // Lagrangian restart: positions and the inactive marks (all particles).
  virtual void set_positions(const std::vector<double>& x, const std::vector<double>& y,
                             const std::vector<bool>& inactive);
  virtual double dt() const = 0;
  virtual double reference_velocity() const = 0;
  virtual double reference_length() const = 0;
  virtual const PhaseTimes& phase_times() const = 0;
  virtual double setup_seconds() const = 0;
  virtual double poisson_setup_seconds() const = 0;  // eisph: once; lisph: the last step's
  virtual std::size_t pressure_unknowns() const = 0;
  virtual bool pressure_singular() const = 0;
  virtual std::size_t neighbour_pairs() const = 0;
  virtual std::size_t interpolated_mirror_points() const = 0;
  virtual ParticleLoss particle_loss() const { return {}; }
  // Lagrangian methods: puts back the loss counts of an earlier step (with
  // set_positions, when a run returns to its last good state after a blow-up).
  virtual void set_particle_loss(const ParticleLoss&) {}
  // One flag per particle: true for a particle taken out of the equations.
  virtual const std::vector<bool>& inactive() const;
  // max_a |rho_a / rho0 - 1| over fluid particles (wcsph; 0 for the others).
  virtual double max_density_deviation() const { return 0; }

 protected:
  virtual StepResult take_step(double max_dt) = 0;
};

// The solver of config.solver.method, on `particles` (the app makes them once,
// geometry/case_particles.hpp). `in_domain` (Lagrangian methods): the fluid
// region; empty: in_fluid(config.geometry, x, y) (geometry/fluid_region.hpp).
std::unique_ptr<FlowSolver> make_flow_solver(const CaseConfig& config, ParticleSet particles, DomainTest in_domain = {});
// The same on make_case_particles(config).
std::unique_ptr<FlowSolver> make_flow_solver(const CaseConfig& config);

}  // namespace eisph
