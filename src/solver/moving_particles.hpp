// Bookkeeping of the Lagrangian methods: the active particles the equations
// see, periodic wrapping, and fluid particles that leave the fluid region.
//
// A fluid particle found outside the fluid region after a step has crossed a
// wall. It is taken out of the equations: marked inactive, its u, v, p set
// to 0, and left where it was found. Each step builds the operators on the
// active particles only (active_particles(): a compacted copy of the set), so
// no operator row or column, no boundary map and no pressure unknown sees it.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "neighbours/neighbour_pairs.hpp"
#include "particles/particle_set.hpp"
#include "solver/flow_solver.hpp"

namespace eisph {

struct ActiveSet {
  ParticleSet particles;   // the active particles (dummy links renumbered)
  std::vector<int> index;  // particle of the full set of each active particle
};

// The state at t = 0 of a Lagrangian run: fluid at rest, walls and inlets
// moving with their prescribed velocity, outlets at their pressure.
FlowState initial_flow_state(const ParticleSet& particles);

// The particles not marked inactive, in their order.
ActiveSet active_particles(const ParticleSet& all, const std::vector<bool>& inactive);

// f on the active particles, from f on all particles.
Eigen::VectorXd gather(const Eigen::VectorXd& all, const ActiveSet& active);
// Writes f of the active particles into f of all particles.
void scatter(const Eigen::VectorXd& active_values, const ActiveSet& active, Eigen::VectorXd& all);

// Periodic x: a position taken back into [x_origin, x_origin + period_x).
double wrap_periodic(const ParticleSet& particles, double x);

// Takes particle a of the full set out of the equations: marks it inactive,
// zeroes its u, v, p and records (x, y) and the state's time in loss.last_lost_*
// (the caller counts it as crossed_wall or isolated).
void take_out_particle(std::size_t a, double x, double y, std::vector<bool>& inactive, FlowState& state,
                       ParticleLoss& loss);

// Marks the active fluid particles outside the domain inactive and zeroes
// their u, v, p; counts them in loss.crossed_wall and records the last one's
// place and the state's time in loss.last_lost_*; returns how many it marked.
std::size_t take_out_lost_particles(const ParticleSet& all, const DomainTest& in_domain,
                                    std::vector<bool>& inactive, FlowState& state, ParticleLoss& loss);

// Particle shifting (Xu, Stansby & Laurence 2009), both Lagrangian methods'
// remedy for particles that bunch in lines and open voids along streamlines:
//   dr_a = C alpha sum_b (rbar_a / r_ab)^2 x_ab / r_ab,  alpha = U_max dt,
// rbar_a the mean distance to a's neighbours (walls and dummies included, so
// particles are also kept off the walls), over the pairs of `ps` (the active
// set, at the positions the pairs were found). Each fluid particle of `ps`
// moves by dr_a in `all` (active.index), and its velocity is carried there:
//   u_a += dr_a . grad u_a,  grad u_a = sum_b V_b (u_b - u_a) grad_a W_ab
// (the difference gradient, Xu et al.'s Taylor correction); u, v are over `ps`.
// These are Xu et al.'s eqs. 35 and 34 as PySPH implements them (its
// SimpleShift, default C = 0.04 as here, and CorrectVelocities), against
// which this was checked; the paper's own text was not at hand.
// With fickian > 0 the displacement is instead Fickian (Lind et al. 2012),
//   dr_a = -A h_a |u_a| dt grad C_a,  grad C_a = sum_b V_b grad_a W_ab,  A = fickian
// (the diffusion coefficient D = A h |u| dt of Skillen et al. 2013; A = 4 is
// PySPH's FickianShift default), with the same velocity correction.
struct Shifting {
  double xu = 0;       // C of Xu's law (0: off)
  double fickian = 0;  // A of the Fickian law (> 0: used instead of Xu's)
  double h_over_dx = 1.2;  // h_a = (h/dx) s_a in the Fickian D
};
void shift_particles(const ParticleSet& ps, const NeighbourPairs& pairs, const ActiveSet& active, Shifting law,
                     double max_speed, double dt, Eigen::VectorXd& u, Eigen::VectorXd& v, ParticleSet& all);

// Fluid particles with a wall particle closer than `distance` (from the pairs).
std::size_t count_near_wall(const ParticleSet& particles, const NeighbourPairs& pairs, double distance);

}  // namespace eisph
