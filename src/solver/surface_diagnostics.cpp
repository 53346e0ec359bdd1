#include "solver/surface_diagnostics.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "operators/mls_interpolation.hpp"

namespace eisph {

SurfaceDiagnostics::SurfaceDiagnostics(const ParticleSet& particles, const QuarticKernel& kernel, double rho, double nu)
    : particles_(particles), mu_(rho * nu), dx_(particles.dx) {
  std::vector<Group> by_index(particles.group_names.size());
  for (std::size_t g = 0; g < by_index.size(); ++g) by_index[g].name = particles.group_names[g];
  for (std::size_t a = 0; a < particles.size(); ++a) {
    switch (particles.kind[a]) {
      case ParticleKind::boundary:
        if (particles.group[a] < 0 || static_cast<std::size_t>(particles.group[a]) >= by_index.size())
          throw std::runtime_error("surface diagnostics: wall particle " + std::to_string(a) + " has no group");
        by_index[static_cast<std::size_t>(particles.group[a])].wall.push_back(static_cast<int>(a));
        break;
      case ParticleKind::inlet: inlet_.push_back(static_cast<int>(a)); break;
      case ParticleKind::outlet: outlet_.push_back(static_cast<int>(a)); break;
      default: break;
    }
  }
  for (auto& g : by_index) {
    if (g.wall.empty()) continue;
    std::vector<SamplePoint> near, far, farther;
    for (const int b : g.wall) {
      const auto ub = static_cast<std::size_t>(b);
      const double nx = particles.normal_x[ub], ny = particles.normal_y[ub];
      near.push_back({particles.x[ub] + dx_ * nx, particles.y[ub] + dx_ * ny});
      far.push_back({particles.x[ub] + 2 * dx_ * nx, particles.y[ub] + 2 * dx_ * ny});
      farther.push_back({particles.x[ub] + 3 * dx_ * nx, particles.y[ub] + 3 * dx_ * ny});
      g.centre_x += particles.x[ub];
      g.centre_y += particles.y[ub];
    }
    g.centre_x /= static_cast<double>(g.wall.size());
    g.centre_y /= static_cast<double>(g.wall.size());
    g.near = build_mls_interpolation(particles, kernel, near);
    g.far = build_mls_interpolation(particles, kernel, far);
    g.farther = build_mls_interpolation(particles, kernel, farther);
    groups_.push_back(std::move(g));
  }
}

std::vector<SurfaceForce> SurfaceDiagnostics::forces(const FlowState& s) const {
  std::vector<SurfaceForce> out;
  for (const auto& g : groups_) {
    SurfaceForce f{g.name};
    const Eigen::VectorXd u1 = g.near * s.u, v1 = g.near * s.v, u2 = g.far * s.u, v2 = g.far * s.v;
    const Eigen::VectorXd u3 = g.farther * s.u, v3 = g.farther * s.v;
    for (std::size_t k = 0; k < g.wall.size(); ++k) {
      const auto b = static_cast<std::size_t>(g.wall[k]);
      const auto e = static_cast<Eigen::Index>(k);
      const double ds = particles_.ds[b], nx = particles_.normal_x[b], ny = particles_.normal_y[b];
      const double p = s.p[static_cast<Eigen::Index>(b)];
      const double dudn = (18 * u1[e] - 9 * u2[e] + 2 * u3[e] - 11 * s.u[static_cast<Eigen::Index>(b)]) / (6 * dx_);
      const double dvdn = (18 * v1[e] - 9 * v2[e] + 2 * v3[e] - 11 * s.v[static_cast<Eigen::Index>(b)]) / (6 * dx_);
      f.pressure_x -= p * nx * ds;
      f.pressure_y -= p * ny * ds;
      f.viscous_x += mu_ * dudn * ds;
      f.viscous_y += mu_ * dvdn * ds;
    }
    out.push_back(f);
  }
  return out;
}

MassBalance SurfaceDiagnostics::mass_balance(const FlowState& s) const {
  const auto flux = [&](const std::vector<int>& set) {
    double q = 0;
    for (const int a : set) {
      const auto ua = static_cast<std::size_t>(a);
      q += (s.u[a] * particles_.normal_x[ua] + s.v[a] * particles_.normal_y[ua]) * particles_.ds[ua];
    }
    return q;
  };
  return {flux(inlet_), -flux(outlet_)};
}

SurfacePressure SurfaceDiagnostics::surface_pressure(const FlowState& s, const std::string& group) const {
  for (const auto& g : groups_) {
    if (g.name != group) continue;
    SurfacePressure out{group, {}, {}, {}, {}};
    for (const int b : g.wall) {
      const auto ub = static_cast<std::size_t>(b);
      out.x.push_back(particles_.x[ub]);
      out.y.push_back(particles_.y[ub]);
      out.theta_deg.push_back(std::atan2(particles_.y[ub] - g.centre_y, -(particles_.x[ub] - g.centre_x)) * 180.0 /
                              std::numbers::pi);
      out.p.push_back(s.p[b]);
    }
    return out;
  }
  throw std::invalid_argument("surface pressure: no wall group '" + group + "'");
}

}  // namespace eisph
