// Solid walls: boundary particles on the wall hold the wall velocity; dummy
// particles outside it take velocity and pressure from the boundary particle
// they are linked to.
//   pressure:  p_dummy = p_link                      (paper)
//   velocity:  copy    u_dummy = u_wall(link)         (paper; first order)
//              mirror  u_dummy = 2 u_wall(link) - u(x_m),  x_m = 2 x_link - x_dummy
// The pressure of the Poisson equation lives on the fluid and boundary
// particles ("unknowns"); P maps it to all particles (dummies copy).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "case/case_config.hpp"
#include "operators/sph_operators.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

class WallBoundary;

// The pressure Poisson matrix on the unknowns (fluid and boundary particles)
// and what its solvers need:
//   A = S L P       the dummies' columns folded onto their linked boundary particles
//   A_s = S L S^T   the couplings among unknowns alone (symmetric for equal volumes)
//   mean_weights    volume-weighted fluid indicator summing to 1: with walls
//                   all round, p is fixed by zero mean over the fluid
struct PressureSystem {
  Eigen::SparseMatrix<double> A, A_s;
  Eigen::VectorXd mean_weights;
};
PressureSystem fold_pressure_system(const SparseMatrix& laplacian, const WallBoundary& boundary,
                                    const ParticleSet& particles);

class WallBoundary {
 public:
  WallBoundary(const ParticleSet& particles, DummyVelocityRule rule);

  // Particle index of each pressure unknown, and the unknown of each particle (-1: dummy).
  const std::vector<int>& unknown_particles() const { return unknown_particle_; }
  const std::vector<int>& unknown_of_particle() const { return unknown_of_; }
  // P (particles x unknowns): p = P p_unknowns.
  const SparseMatrix& pressure_prolongation() const { return prolongation_; }
  // S (unknowns x particles): the rows of the unknowns.
  const SparseMatrix& unknown_rows() const { return restriction_; }

  // Boundary particles get the wall velocity, then dummies their rule's value.
  void apply_velocity(Eigen::VectorXd& u, Eigen::VectorXd& v) const;
  // The same rule for a velocity correction (wall velocity 0): boundary
  // particles 0, dummies 0 (copy) or -u(x_m) (mirror).
  void apply_homogeneous(Eigen::VectorXd& u, Eigen::VectorXd& v) const;

  DummyVelocityRule rule() const { return rule_; }

 private:
  template <bool homogeneous>
  void apply(Eigen::VectorXd& u, Eigen::VectorXd& v) const;

  DummyVelocityRule rule_;
  std::vector<int> boundary_;  // boundary particle indices
  std::vector<double> wall_u_, wall_v_;
  std::vector<int> dummy_, dummy_link_, dummy_mirror_;  // mirror: particle at x_m
  std::vector<int> unknown_particle_, unknown_of_;
  SparseMatrix prolongation_, restriction_;
};

}  // namespace eisph
