// What the two Lagrangian methods (lisph, wcsph) share: the particle set
// whose fluid positions change, the inactive marks of particles lost through
// a wall, the wall guard, the flow state and the bookkeeping the run loop
// reads. A method derives from it and implements step(), ending each step
// with end_of_step(), which applies the wall guard and takes out the fluid
// particles found outside the fluid region (solver/moving_particles.hpp).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "solver/flow_solver.hpp"
#include "solver/moving_particles.hpp"
#include "solver/wall_guard.hpp"

namespace eisph {

class LagrangianSolver : public FlowSolver {
 public:
  const ParticleSet& particles() const override { return particles_; }
  const QuarticKernel& kernel() const override { return kernel_; }
  const FlowState& state() const override { return state_; }
  void set_state(FlowState state) override;  // throws std::invalid_argument if the sizes do not match
  // A restart's positions and inactive marks; the inactive particles are
  // counted as crossed_wall (a checkpoint does not say why each was taken out).
  void set_positions(const std::vector<double>& x, const std::vector<double>& y,
                     const std::vector<bool>& inactive);
  double dt() const override { return dt_; }
  double reference_velocity() const override { return u_ref_; }
  double reference_length() const override { return l_ref_; }
  const PhaseTimes& phase_times() const override { return times_; }
  double setup_seconds() const override { return setup_seconds_; }
  std::size_t neighbour_pairs() const override { return pair_count_; }
  std::size_t interpolated_mirror_points() const { return interpolated_mirrors_; }
  ParticleLoss particle_loss() const { return loss_; }
  const std::vector<bool>& inactive() const override { return inactive_; }
  std::optional<ParticlePlacement> placement() const override;
  void set_placement(const ParticlePlacement& placement) override;  // set_positions, then the loss counts if given

 protected:
  // The case's particles (made by the app, app/case_particles.hpp), its
  // kernel, fluid and reference values; the state starts as initial_flow_state(). Throws std::invalid_argument for a
  // reference velocity or length that is not > 0, or no domain test.
  LagrangianSolver(const FlowOptions& options, ParticleSet particles, DomainTest in_domain, const char* name);

  // The wall guard and the loss test after the positions' update (the last
  // act of every step); the state's time and step advance by one dt.
  void end_of_step();
  // The run loop's record of the particle losses (solver/method_reports.cpp),
  // with a method's own text added to the log line and the closing line.
  MethodRecord loss_record(double steps, const std::string& log_extra, const std::string& closing_extra) const;
  // Setup done: the seconds since construction began.
  void finish_setup();
  // 1 on the fluid particles of `ps`, 0 elsewhere.
  static Eigen::VectorXd fluid_indicator(const ParticleSet& ps);

  std::chrono::steady_clock::time_point setup_start_ = std::chrono::steady_clock::now();
  FlowOptions options_;
  DomainTest in_domain_;
  ParticleSet particles_;  // all particles; fluid positions change
  QuarticKernel kernel_;
  std::vector<bool> inactive_;
  double dt_ = 0, dt_nominal_ = 0, u_ref_, l_ref_, nu_, force_x_, force_y_;  // dt_: this step's, <= dt_nominal_ (eq. 22)
  FlowState state_;
  PhaseTimes times_;
  ParticleLoss loss_;
  WallGuard wall_guard_{particles_};  // keeps fluid particles off the walls (after the positions' update)
  double setup_seconds_ = 0;
  std::size_t pair_count_ = 0, interpolated_mirrors_ = 0;
};

}  // namespace eisph
