// Keeping moving fluid particles off the walls (Lagrangian methods only).
//
// Nothing in the Lagrangian schemes themselves stops a particle's position
// error from carrying it through a wall: on the cavity the lid drives fluid
// into the side walls' top corners, and without this guard LISPH lost its
// first particle at step 46 and WCSPH at step 122 on a 20 x 20 cavity. The
// guard is a wall condition on positions, the kinematic counterpart of the
// no-penetration condition on velocity:
//   after a position update, a fluid particle whose distance to a wall
//   particle w, measured along w's normal n_w (into the fluid),
//     d = (x - x_w) . n_w
//   is below c s_w (c = clearance, s_w the wall particle's spacing) is put
//   back at d = c s_w along n_w, and the part of its velocity into the wall
//   (u . n_w < 0) is removed. The wall particles checked: every one within
//   2 s_w whose strip |(x - x_w) x n_w| <= s_w/2 the particle is in (then once
//   more after a push: a corner's other wall); outside every strip, the
//   nearest. (Checking the nearest wall particle only was a defect: near the
//   cavity's lid corners a particle clear of the side wall's nearest particle
//   went out through the lid; lisph, 20 x 20, C_t = 0.2, lost one that way
//   at t ~ 5 s, none after the fix.)
// Every such correction is counted and reported ("pushed off a wall"); a
// particle that still ends up outside the fluid region is lost, as before.
// c = 0.5: half a spacing, the wall particle's own share of the gap (the
// lattice starts fluid particles 1 dx from the wall, curved walls at >= 0.5 dx).
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "neighbours/point_grid.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

class WallGuard {
 public:
  static constexpr double clearance = 0.5;

  // The wall particles (kind boundary) of `particles`, which do not move.
  explicit WallGuard(const ParticleSet& particles);

  // Applies the guard to the active fluid particles of `particles` (positions
  // and velocities u, v over all particles); returns how many it corrected.
  std::size_t apply(ParticleSet& particles, const std::vector<bool>& inactive, Eigen::VectorXd& u,
                    Eigen::VectorXd& v) const;

 private:
  struct Wall {
    double x, y, nx, ny, spacing;
  };
  std::vector<Wall> walls_;
  // The walls in a grid of cells of 3 spacings: a particle within 1.5
  // spacings of a wall finds its nearest wall particle among the 3 x 3 cells.
  PointGrid grid_;
  double period_x_ = 0;
};

}  // namespace eisph
