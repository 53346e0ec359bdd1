#include "boundary/wall_boundary.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace eisph {

namespace {

// The particle sitting at each dummy's mirror point 2 x_link - x_dummy. On a
// lattice the mirror point is always a lattice node inside the walls.
std::vector<int> find_mirror_particles(const ParticleSet& particles, const std::vector<int>& dummies) {
  const double dx = particles.dx;
  std::map<std::pair<long, long>, int> at_node;
  for (std::size_t a = 0; a < particles.size(); ++a)
    if (particles.kind[a] != ParticleKind::dummy)
      at_node[{std::lround(particles.x[a] / dx), std::lround(particles.y[a] / dx)}] = static_cast<int>(a);
  std::vector<int> mirror;
  mirror.reserve(dummies.size());
  for (const int d : dummies) {
    const auto l = static_cast<std::size_t>(particles.link[static_cast<std::size_t>(d)]);
    const auto ud = static_cast<std::size_t>(d);
    const double xm = 2 * particles.x[l] - particles.x[ud], ym = 2 * particles.y[l] - particles.y[ud];
    const auto it = at_node.find({std::lround(xm / dx), std::lround(ym / dx)});
    const bool hit = it != at_node.end() &&
                     std::hypot(particles.x[static_cast<std::size_t>(it->second)] - xm,
                                particles.y[static_cast<std::size_t>(it->second)] - ym) < 1e-6 * dx;
    if (!hit)
      throw std::runtime_error("mirror dummy-velocity rule: no fluid or boundary particle at the mirror point (" +
                               std::to_string(xm) + ", " + std::to_string(ym) + ") of dummy " + std::to_string(d) +
                               "; use solver.dummy_velocity = \"copy\" for this distribution");
    mirror.push_back(it->second);
  }
  return mirror;
}

}  // namespace

WallBoundary::WallBoundary(const ParticleSet& particles, DummyVelocityRule rule) : rule_(rule) {
  const std::size_t n = particles.size();
  unknown_of_.assign(n, -1);
  for (std::size_t a = 0; a < n; ++a) {
    switch (particles.kind[a]) {
      case ParticleKind::boundary:
        boundary_.push_back(static_cast<int>(a));
        wall_u_.push_back(particles.prescribed_u[a]);
        wall_v_.push_back(particles.prescribed_v[a]);
        [[fallthrough]];
      case ParticleKind::fluid:
        unknown_of_[a] = static_cast<int>(unknown_particle_.size());
        unknown_particle_.push_back(static_cast<int>(a));
        break;
      case ParticleKind::dummy: {
        const int l = particles.link[a];
        if (l < 0 || particles.kind[static_cast<std::size_t>(l)] != ParticleKind::boundary)
          throw std::runtime_error("dummy particle " + std::to_string(a) + " is not linked to a boundary particle");
        dummy_.push_back(static_cast<int>(a));
        dummy_link_.push_back(l);
        break;
      }
    }
  }
  if (rule_ == DummyVelocityRule::mirror) dummy_mirror_ = find_mirror_particles(particles, dummy_);

  const auto rows = static_cast<Eigen::Index>(n), cols = static_cast<Eigen::Index>(unknown_particle_.size());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(n);
  for (std::size_t a = 0; a < n; ++a) {
    const int source = particles.kind[a] == ParticleKind::dummy ? particles.link[a] : static_cast<int>(a);
    t.emplace_back(static_cast<int>(a), unknown_of_[static_cast<std::size_t>(source)], 1.0);
  }
  prolongation_.resize(rows, cols);
  prolongation_.setFromTriplets(t.begin(), t.end());
  t.clear();
  for (std::size_t k = 0; k < unknown_particle_.size(); ++k)
    t.emplace_back(static_cast<int>(k), unknown_particle_[k], 1.0);
  restriction_.resize(cols, rows);
  restriction_.setFromTriplets(t.begin(), t.end());
}

template <bool homogeneous>
void WallBoundary::apply(Eigen::VectorXd& u, Eigen::VectorXd& v) const {
  for (std::size_t k = 0; k < boundary_.size(); ++k) {
    u[boundary_[k]] = homogeneous ? 0.0 : wall_u_[k];
    v[boundary_[k]] = homogeneous ? 0.0 : wall_v_[k];
  }
  for (std::size_t k = 0; k < dummy_.size(); ++k) {
    const int d = dummy_[k], l = dummy_link_[k];
    if (rule_ == DummyVelocityRule::copy) {
      u[d] = u[l];
      v[d] = v[l];
    } else {
      const int m = dummy_mirror_[k];
      u[d] = 2 * u[l] - u[m];
      v[d] = 2 * v[l] - v[m];
    }
  }
}

void WallBoundary::apply_velocity(Eigen::VectorXd& u, Eigen::VectorXd& v) const { apply<false>(u, v); }
void WallBoundary::apply_homogeneous(Eigen::VectorXd& u, Eigen::VectorXd& v) const { apply<true>(u, v); }

PressureSystem fold_pressure_system(const SparseMatrix& laplacian, const WallBoundary& boundary,
                                    const ParticleSet& particles) {
  const SparseMatrix rows = boundary.unknown_rows() * laplacian;
  PressureSystem system;
  system.A = (rows * boundary.pressure_prolongation()).pruned();
  system.A_s = (rows * SparseMatrix(boundary.unknown_rows().transpose())).pruned();
  const auto& unknowns = boundary.unknown_particles();
  system.mean_weights = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(unknowns.size()));
  for (std::size_t k = 0; k < unknowns.size(); ++k) {
    const auto a = static_cast<std::size_t>(unknowns[k]);
    if (particles.kind[a] == ParticleKind::fluid) system.mean_weights[static_cast<Eigen::Index>(k)] = particles.volume[a];
  }
  system.mean_weights /= system.mean_weights.sum();
  return system;
}

}  // namespace eisph
