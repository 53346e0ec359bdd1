// What the boundary particles tell about the flow, as fixed linear maps of
// the fields (built once, like the operators):
//   forces on a wall or body    F = sum_b (-p_b n_b + mu (du/dn)_b) ds_b
//                               (n_b: unit normal into the fluid; on a no-slip
//                               wall the viscous traction is mu du/dn, since
//                               tangential derivatives and d(u.n)/dn vanish there)
//   du/dn at b                  (4 u(x_b + dx n) - u(x_b + 2 dx n) - 3 u_b) / (2 dx),
//                               second order, u at the two points by MLS
//   mass balance                inflow  =  sum_inlet  (u.n) ds,
//                               outflow = -sum_outlet (u.n) ds  (trapezoid rule:
//                               the wall corners, u = 0, close each end)
#pragma once

#include <string>
#include <vector>

#include "kernel/quartic_kernel.hpp"
#include "operators/sph_operators.hpp"
#include "particles/particle_set.hpp"
#include "solver/eisph_solver.hpp"

namespace eisph {

struct SurfaceForce {
  std::string group;  // "lower", "upper", a body's name, ...
  double pressure_x = 0, pressure_y = 0;  // -sum p n ds (N/m, per unit depth)
  double viscous_x = 0, viscous_y = 0;    // sum mu du/dn ds
  double x() const { return pressure_x + viscous_x; }
  double y() const { return pressure_y + viscous_y; }
};

struct MassBalance {
  double inflow = 0, outflow = 0;  // m^2/s per unit depth
  double imbalance() const { return inflow != 0 ? (outflow - inflow) / inflow : 0.0; }
};

// The boundary particles of one group, with what is sampled there.
struct SurfacePressure {
  std::string group;
  std::vector<double> x, y, theta_deg;  // theta: angle from the front point (-x side), over the top
  std::vector<double> p;
};

class SurfaceDiagnostics {
 public:
  SurfaceDiagnostics(const ParticleSet& particles, const QuarticKernel& kernel, double rho, double nu);

  std::vector<SurfaceForce> forces(const FlowState& s) const;  // one per group with wall particles
  MassBalance mass_balance(const FlowState& s) const;
  bool has_open_boundaries() const { return !inlet_.empty() || !outlet_.empty(); }
  SurfacePressure surface_pressure(const FlowState& s, const std::string& group) const;

 private:
  struct Group {
    std::string name;
    std::vector<int> wall;  // its boundary particles
    SparseMatrix near, far; // MLS at x_b + dx n_b and x_b + 2 dx n_b (rows: wall particles)
    double centre_x = 0, centre_y = 0;
  };
  const ParticleSet& particles_;
  double mu_, dx_;
  std::vector<Group> groups_;
  std::vector<int> inlet_, outlet_;
};

}  // namespace eisph
